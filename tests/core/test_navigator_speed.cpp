// The speed law does not trust one reading: a disc's free distance shrinks
// at once but grows by at most free_growth_mm per reading, so a single
// no-echo reading cannot release full speed.
#include <catch2/catch.hpp>

#include "core/navigator.h"

using namespace safepath;

namespace {
Navigator<100, 100> g_speed_navigator;
}

TEST_CASE("Speed law: one no-echo reading raises the commanded speed by at most the bound", "[core][navigator][speed]") {
  NavigatorConfig config;
  REQUIRE(g_speed_navigator.configure(config) == ParamCheck::ok);
  g_speed_navigator.set_origin(GridPose{1.55, 5.05, 0.0});
  g_speed_navigator.set_goal(Cell{90, 50});  // straight ahead in free space
  static const SonarMount mounts[1] = {{166, 27, 10}};
  SonarReading reading{0, 600, 0, true};
  NavigatorInput in;
  in.link_up = true;
  in.readings = &reading;
  in.reading_count = 1;
  in.mounts = mounts;
  in.mount_count = 1;
  // An obstacle 600 mm ahead, seen for a while.
  NavigatorOutput out;
  for (int tick = 0; tick < 5; ++tick) {
    in.now_us = 100000u * static_cast<unsigned>(tick);
    out = g_speed_navigator.tick(in);
  }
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
