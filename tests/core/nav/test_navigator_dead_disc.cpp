// A dead front disc: the navigator sweeps the heading while it drives, so
// the live discs' axes cross the sector only the dead disc covered; with
// every disc alive, or the sweep off, it drives straight.
#include <vector>

#include "core/nav/navigator.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {
Navigator<100, 100> g_dead_disc_navigator;

// The rotations commanded while driving over the last 3 s of 12 s, the
// robot standing at (1.55, 5.05) facing a goal straight ahead; disc 1
// (10 degrees left) reads `disc1_mm` throughout, the others no echo.
std::vector<int> driving_rotations(const NavigatorConfig& config, double disc1_mm, std::uint32_t* dead_mask) {
  static const SonarMount mounts[4] = {{150, 100, 30}, {166, 27, 10}, {166, -27, -10}, {150, -100, -30}};
  REQUIRE(g_dead_disc_navigator.configure(config) == ParamCheck::ok);
  g_dead_disc_navigator.set_origin(GridPose{1.55, 5.05, 0.0});
  g_dead_disc_navigator.set_goal(Cell{90, 50});
  SonarReading readings[4] = {{0, 5000, 0, true}, {1, 5000, 0, true}, {2, 5000, 0, true}, {3, 5000, 0, true}};
  readings[1].range_mm = static_cast<std::uint16_t>(disc1_mm);
  NavigatorInput in;
  in.link_up = true;
  in.readings = readings;
  in.reading_count = 4;
  in.mounts = mounts;
  in.mount_count = 4;
  in.now_us = 1000000;
  std::vector<int> rotations;
  for (int tick = 0; tick < 120; ++tick, in.now_us += 100000) {
    const NavigatorOutput out = g_dead_disc_navigator.tick(in);
    if (tick >= 90 && out.translation_mm_s > 0) rotations.push_back(out.rotation_deg_s);
    *dead_mask = out.dead_discs;
  }
  return rotations;
}
}  // namespace

TEST_CASE("Navigator: with a front disc dead the heading sweeps both ways while driving",
          "[core][navigator][dead_disc]") {
  const NavigatorConfig config;
  REQUIRE(config.dead_front_scan_deg_s == 40);
  std::uint32_t dead = 0;
  // 50 mm held for 2 s: marked dead; then ignored (its echo fades from the guard in 4 s).
  const std::vector<int> rotations = driving_rotations(config, 50.0, &dead);
  CHECK(dead == (1u << 1));
  REQUIRE(rotations.size() >= 20);
  int left = 0, right = 0;
  for (const int r : rotations) {
    CHECK(r <= config.follower.max_turn_deg_s);  // the sweep keeps to the turn-rate limit
    CHECK(r >= -config.follower.max_turn_deg_s);
    if (r >= 30) ++left;
    if (r <= -30) ++right;
  }
  CHECK(left >= 8);
  CHECK(right >= 8);
}

TEST_CASE("Navigator: with every disc alive, or the sweep off, the robot drives straight",
          "[core][navigator][dead_disc]") {
  std::uint32_t dead = 0;
  for (const std::vector<int>& rotations : {driving_rotations(NavigatorConfig{}, 5000.0, &dead), [&] {
                                              NavigatorConfig off;
                                              off.dead_front_scan_deg_s = 0;
                                              return driving_rotations(off, 50.0, &dead);
                                            }()}) {
    REQUIRE(rotations.size() >= 20);
    for (const int r : rotations) CHECK(r > -10);
    for (const int r : rotations) CHECK(r < 10);
  }
}
