// The speed law does not trust one reading: a disc's free distance shrinks
// at once but grows by at most free_growth_mm per reading, from zero at the
// start, so a single no-echo reading cannot release full speed; driving
// consumes it until the next reading; the path ahead on the robot's own
// trail counts as free (the trail credit); and towards space nothing has
// shown free the robot drives at most the unseen-space speed.
#include <cmath>

#include "core/nav/navigator.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {
Navigator<100, 100> g_speed_navigator;

// The navigator configured with `config` (the defaults unless given), its
// robot at (1.55, 5.05) facing a goal straight ahead in free space; one
// front disc reading `reading`.
NavigatorInput start_with_one_disc(const SonarReading& reading, const NavigatorConfig& config = NavigatorConfig{}) {
  static const SonarMount mounts[1] = {{166, 27, 10}};
  REQUIRE(g_speed_navigator.configure(config) == ParamCheck::ok);
  g_speed_navigator.set_origin(GridPose{1.55, 5.05, 0.0});
  g_speed_navigator.set_goal(Cell{90, 50});
  NavigatorInput in;
  in.link_up = true;
  in.readings = &reading;
  in.reading_count = 1;
  in.mounts = mounts;
  in.mount_count = 1;
  return in;
}

// `ticks` more ticks of the navigator, 0.1 s apart after in.now_us (the
// first at in.now_us itself when `from_start`); the last one's output.
NavigatorOutput run_ticks(NavigatorInput& in, int ticks, bool from_start = false) {
  NavigatorOutput out;
  for (int tick = 0; tick < ticks; ++tick) {
    if (tick > 0 || !from_start) in.now_us += 100000;
    out = g_speed_navigator.tick(in);
  }
  return out;
}
}  // namespace

TEST_CASE("Speed law: one no-echo reading raises the commanded speed by at most the bound",
          "[core][navigator][speed]") {
  const NavigatorConfig config;
  SonarReading reading{0, 600, 0, true};
  NavigatorInput in = start_with_one_disc(reading);
  // An obstacle 600 mm ahead, seen for a while.
  NavigatorOutput out = run_ticks(in, 5, true);
  REQUIRE(out.state == NavigatorState::navigating);
  CHECK(g_speed_navigator.free_ahead_mm() == Approx(600.0));
  const int before = out.translation_mm_s;
  // Then one reading with no echo.
  reading.range_mm = 5000;
  in.now_us += 100000;
  out = g_speed_navigator.tick(in);
  CHECK(g_speed_navigator.free_ahead_mm() == Approx(600.0 + config.free_growth_mm));
  const double bound_mm_s = config.follower.free_distance_gain_per_s * config.free_growth_mm;
  CHECK(out.translation_mm_s - before <= bound_mm_s + 1.0);
  CHECK(out.translation_mm_s < config.follower.max_speed_mm_s);
  // A nearer echo counts at once.
  reading.range_mm = 300;
  in.now_us += 100000;
  out = g_speed_navigator.tick(in);
  CHECK(g_speed_navigator.free_ahead_mm() == Approx(300.0));
  CHECK(out.translation_mm_s <= 25);
}

// A reading lost on the link (or a disc late in the firing order) must not
// keep vouching for space the robot has since driven into: until its next
// reading, a disc's free distance shrinks by the distance driven.
TEST_CASE("Speed law: driving consumes a disc's free distance until its next reading", "[core][navigator][speed]") {
  const NavigatorConfig config;
  SonarReading reading{0, 900, 0, true};
  NavigatorInput in = start_with_one_disc(reading);
  // From nothing known, 900 mm take six readings (150 mm each).
  run_ticks(in, 8, true);
  REQUIRE(g_speed_navigator.free_ahead_mm() == Approx(900.0));
  // No readings arrive; odometry says the robot drove 120 mm, then 80 mm more.
  in.reading_count = 0;
  in.drive.odometry.x_mm = 120;
  in.now_us += 100000;
  g_speed_navigator.tick(in);
  CHECK(g_speed_navigator.free_ahead_mm() == Approx(780.0));
  in.drive.odometry.x_mm = 200;
  in.now_us += 100000;
  const NavigatorOutput out = g_speed_navigator.tick(in);
  CHECK(g_speed_navigator.free_ahead_mm() == Approx(700.0));
  CHECK(out.translation_mm_s <=
        config.follower.free_distance_gain_per_s * (700.0 - config.follower.stop_margin_mm) + 1.0);
  // The next reading sets it again.
  in.reading_count = 1;
  reading.range_mm = 650;
  in.now_us += 100000;
  g_speed_navigator.tick(in);
  CHECK(g_speed_navigator.free_ahead_mm() == Approx(650.0));
}

// At the start nothing has been seen ahead: the free distance starts at
// zero and grows by the bound per reading, so the first no-echo readings
// cannot send the robot off at full speed into a corner its sonars miss.
TEST_CASE("Speed law: the free distance starts at zero and grows by the bound per reading",
          "[core][navigator][speed]") {
  const NavigatorConfig config;
  SonarReading reading{0, 5000, 0, true};  // no echo, every tick
  NavigatorInput in = start_with_one_disc(reading);
  for (int tick = 0; tick < 8; ++tick) {
    in.now_us = 100000u * static_cast<unsigned>(tick);
    const NavigatorOutput out = g_speed_navigator.tick(in);
    const double grown_mm = config.free_growth_mm * (tick + 1);
    CHECK(g_speed_navigator.free_ahead_mm() == Approx(grown_mm));
    const double bound_mm_s = config.follower.free_distance_gain_per_s * (grown_mm - config.follower.stop_margin_mm);
    CHECK(out.translation_mm_s <= std::fmax(bound_mm_s, 0.0) + 1.0);
  }
}

// The way back on the robot's own trail: the space its body has been
// through vouches for the path ahead, so a short echo ahead (a phantom the
// sonar keeps hearing where the robot has already driven) does not hold
// it to the sonar's speed; off the trail the same echo does.
TEST_CASE("Speed law: a path on the robot's trail is driven faster than the sonar's free distance allows",
          "[core][navigator][speed]") {
  // The trail credit alone: nothing is heard here, so beside the trail all
  // is unseen, which the unseen-space limit (checked at the end) caps.
  NavigatorConfig config;
  config.unseen.speed_mm_s = 0.0;
  const double sonar_bound_mm_s = config.follower.free_distance_gain_per_s * (400.0 - config.follower.stop_margin_mm);
  // Out: 1.5 m along +x in 25 mm steps, nothing heard.
  SonarReading reading{0, 5000, 0, true};
  NavigatorInput in = start_with_one_disc(reading, config);
  std::uint64_t now_us = 0;
  for (int step = 0; step <= 60; ++step, now_us += 100000) {
    in.now_us = now_us;
    in.drive.odometry.x_mm = 25.0 * step;
    g_speed_navigator.tick(in);
  }
  // Turned round in place, sent back to the start; an echo 400 mm ahead.
  in.drive.odometry.theta_deg = 180.0;
  g_speed_navigator.set_goal(Cell{16, 50});
  reading.range_mm = 400;
  in.now_us = now_us;
  const NavigatorOutput back = run_ticks(in, 5, true);
  REQUIRE(back.state == NavigatorState::navigating);
  REQUIRE(g_speed_navigator.free_ahead_mm() == Approx(400.0));
  CHECK(back.translation_mm_s > sonar_bound_mm_s + 50.0);
  CHECK(back.translation_mm_s <= config.follower.max_speed_mm_s);
  // The credit never overrides the guard: an echo within the guard's
  // radius ahead (100 mm from the disc, 266 mm from the centre) stops the
  // robot on the trail as anywhere.
  reading.range_mm = 100;
  const NavigatorOutput blocked = run_ticks(in, 1);
  REQUIRE(blocked.state == NavigatorState::navigating);
  CHECK(blocked.translation_mm_s == 0);

  // The same echo with no trail ahead: the sonar's speed.
  SonarReading fresh_reading{0, 400, 0, true};
  NavigatorInput fresh = start_with_one_disc(fresh_reading, config);
  const NavigatorOutput out = run_ticks(fresh, 5, true);
  REQUIRE(out.state == NavigatorState::navigating);
  CHECK(out.translation_mm_s <= sonar_bound_mm_s + 1.0);
}

TEST_CASE("Speed law: towards space nothing has shown free, at most the unseen-space speed",
          "[core][navigator][speed][unseen]") {
  // No echo at all: the disc's free distance grows to full speed, but no
  // cell beyond the body is seen free.
  for (const double unseen_mm_s : {100.0, 0.0}) {
    NavigatorConfig config;
    config.unseen.speed_mm_s = unseen_mm_s;
    SonarReading reading{0, 5000, 0, true};
    NavigatorInput in = start_with_one_disc(reading, config);
    int fastest = 0;
    for (int tick = 0; tick < 60; ++tick) {
      const NavigatorOutput out = run_ticks(in, 1, tick == 0);
      REQUIRE(out.state == NavigatorState::navigating);
      if (out.translation_mm_s > fastest) fastest = out.translation_mm_s;
      in.drive.odometry.x_mm += out.translation_mm_s * 0.1;  // the robot drives what it was told
    }
    if (unseen_mm_s > 0.0) {
      CHECK(fastest == static_cast<int>(unseen_mm_s));
    } else {
      CHECK(fastest == config.follower.max_speed_mm_s);
    }
  }
}
