#include <cmath>

#include "core/nav/follower.h"
#include "tests/support/catch.h"

using namespace safepath;

TEST_CASE("Follower: forward speed proportional to the free distance ahead, never above 250 mm/s", "[core][follower]") {
  const FollowerConfig c;
  const GridPose pose{1.0, 1.0, 0.0};
  const auto at = [&](double free_mm) { return follow(pose, 2.0, 1.0, 5.0, 1.0, free_mm, c).translation_mm_s; };
  CHECK(at(200) == 0);    // inside the stop margin
  CHECK(at(450) == 100);  // 0.5 * (450 - 250)
  CHECK(at(650) == 200);
  CHECK(at(5000) == 250);
  CHECK(at(1000) == 250);
}

TEST_CASE("Follower: turns in place when the heading error is large, and steers towards the target",
          "[core][follower]") {
  const FollowerConfig c;
  // Target straight "up" the map (-y) from a robot facing +x: a left turn (counter-clockwise).
  const auto left = follow(GridPose{1.0, 1.0, 0.0}, 1.0, 0.0, 1.0, -3.0, 3000, c);
  CHECK(left.translation_mm_s == 0);
  CHECK(left.rotation_deg_s > 0);
  const auto right = follow(GridPose{1.0, 1.0, 0.0}, 1.0, 2.0, 1.0, 5.0, 3000, c);
  CHECK(right.rotation_deg_s < 0);
  CHECK(std::abs(right.rotation_deg_s) <= 60);
  // Small error: drives and corrects.
  const auto slight = follow(GridPose{1.0, 1.0, 0.0}, 2.0, 1.1, 5.0, 1.0, 3000, c);
  CHECK(slight.translation_mm_s > 200);
  CHECK(slight.rotation_deg_s < 0);
}

TEST_CASE("Follower: stops at the goal within the tolerance and slows down before it", "[core][follower]") {
  const FollowerConfig c;
  CHECK(follow(GridPose{1.0, 1.0, 0.0}, 1.05, 1.0, 1.1, 1.0, 3000, c).arrived);
  const auto near = follow(GridPose{1.0, 1.0, 0.0}, 1.2, 1.0, 1.2, 1.0, 3000, c);
  CHECK_FALSE(near.arrived);
  CHECK(near.translation_mm_s <= 200);  // 1.0 /s * 200 mm
}

TEST_CASE("Follower: a goal the wall ahead keeps out of reach counts as reached within 0.3 m", "[core][follower]") {
  const FollowerConfig c;
  CHECK(follow(GridPose{1.0, 1.0, 0.0}, 1.2, 1.0, 1.2, 1.0, 200, c).arrived);
  CHECK_FALSE(follow(GridPose{1.0, 1.0, 0.0}, 1.5, 1.0, 1.5, 1.0, 200, c).arrived);  // too far: keep trying
}
