// Angles and frames of the map pose.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "core/nav/grid_pose.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {
bool same_bits(double a, double b) {
  std::uint64_t x = 0, y = 0;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}
}  // namespace

TEST_CASE("wrap_angle is std::remainder bit for bit within three half-turns", "[nav][pose]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> within(-3.0 * kPiValue, 3.0 * kPiValue);
  int differing = 0;
  for (int k = 0; k < 200000; ++k) {
    const double a = within(rng);
    if (!same_bits(wrap_angle(a), std::remainder(a, 2.0 * kPiValue))) ++differing;
  }
  CHECK(differing == 0);
  // At whole turns the zero's sign may differ (-2 pi + 2 pi is +0): equal values.
  for (const double a : {0.0, kPiValue, -kPiValue, 2.0 * kPiValue, -2.0 * kPiValue, 1e-300, -1e-300}) {
    CHECK(wrap_angle(a) == std::remainder(a, 2.0 * kPiValue));
  }
}

TEST_CASE("wrap_angle keeps far angles in range and close to the exact remainder", "[nav][pose]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> far(-2000.0, 2000.0);
  for (int k = 0; k < 20000; ++k) {
    const double a = far(rng);
    const double w = wrap_angle(a);
    REQUIRE(w >= -kPiValue);
    REQUIRE(w <= kPiValue);
    const double exact = std::remainder(a, 2.0 * kPiValue);
    // Near +-pi the two may pick opposite ends of the same angle.
    CHECK(std::fabs(std::remainder(w - exact, 2.0 * kPiValue)) < 1e-12);
  }
  CHECK(std::isnan(wrap_angle(NAN)));
}

TEST_CASE("The three frames agree: odometry, map and world", "[nav][pose][frames]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double height_m = 10.0;
  for (int k = 0; k < 2000; ++k) {
    // Where odometry started, in the world frame (y up, counter-clockwise).
    const WorldPose start{10.0 * unit(rng), 10.0 * unit(rng), (2.0 * unit(rng) - 1.0) * kPiValue};
    // Odometry since: x forward, y left (mm), theta counter-clockwise (deg).
    const double x_mm = 4000.0 * (unit(rng) - 0.5), y_mm = 4000.0 * (unit(rng) - 0.5);
    const double theta_deg = 360.0 * (unit(rng) - 0.5);
    // The same motion composed in the world frame.
    const double c = std::cos(start.theta_rad), s = std::sin(start.theta_rad);
    const WorldPose moved{start.x_m + (x_mm * c - y_mm * s) * 1e-3, start.y_m + (x_mm * s + y_mm * c) * 1e-3,
                          start.theta_rad + theta_deg * kPiValue / 180.0};
    const GridPose via_odometry = from_odometry(world_to_map(start, height_m), x_mm, y_mm, theta_deg);
    const GridPose via_world = world_to_map(moved, height_m);
    INFO("case " << k);
    REQUIRE(via_odometry.x_m == Approx(via_world.x_m).margin(1e-9));
    REQUIRE(via_odometry.y_m == Approx(via_world.y_m).margin(1e-9));
    REQUIRE(std::fabs(wrap_angle(via_odometry.heading_rad - via_world.heading_rad)) < 1e-9);
  }
}

TEST_CASE("World and map poses convert exactly both ways, and a left turn is a positive command",
          "[nav][pose][frames]") {
  const WorldPose w{1.25, 3.5, 0.75};
  const GridPose m = world_to_map(w, 10.0);
  CHECK(m.x_m == 1.25);
  CHECK(m.y_m == 6.5);  // y down from the top edge
  CHECK(m.heading_rad == -0.75);
  const WorldPose back = map_to_world(m, 10.0);
  CHECK(back.x_m == w.x_m);
  CHECK(back.y_m == w.y_m);
  CHECK(back.theta_rad == w.theta_rad);
  CHECK_FALSE(std::signbit(world_to_map(WorldPose{0.0, 0.0, 0.0}, 1.0).heading_rad));  // heading 0 stays +0
  // Towards the map's -y (up as drawn, to the robot's left when it faces
  // +x) is counter-clockwise: a positive rotation command.
  CHECK(ccw_deg_s_from_map_rad_s(-0.5) == Approx(28.6478897565));
  CHECK(ccw_deg_s_from_map_rad_s(0.5) < 0.0);
}
