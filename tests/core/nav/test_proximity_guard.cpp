// The proximity guard: remembered echoes limit the forward speed so the
// robot can stop before its disc reaches them, along the arc it drives;
// rotation and motion away from an echo stay free.
#include <cmath>
#include <random>

#include "core/nav/proximity_guard.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {

constexpr double kRadiusMm = 250.0;

ProximityGuard<8> guard_with(const ProximityGuardConfig& config = ProximityGuardConfig{}) {
  ProximityGuard<8> g;
  g.configure(config, kRadiusMm);
  return g;
}

// An echo whose axis point lands at (x, y): a sensor at the robot's centre
// looking straight at it.
template <std::size_t N>
void echo_at(ProximityGuard<N>& g, double from_x, double from_y, double x, double y, std::uint64_t now_us) {
  const double dx = x - from_x, dy = y - from_y;
  const double range = std::hypot(dx, dy);
  g.add_echo(from_x, from_y, dx / range, dy / range, range * 1000.0, now_us);
}

}  // namespace

TEST_CASE("Proximity guard: nothing remembered, nothing limited", "[core][guard]") {
  const auto g = guard_with();
  CHECK(g.speed_limit_mm_s(GridPose{1.0, 1.0, 0.0}, 250.0, 0.0, 0) == Approx(250.0));
  CHECK(g.speed_limit_mm_s(GridPose{1.0, 1.0, 0.0}, 0.0, 30.0, 0) == Approx(0.0));
}

TEST_CASE("Proximity guard: an echo ahead limits the speed to what can stop in time", "[core][guard]") {
  ProximityGuardConfig config;
  auto g = guard_with(config);
  echo_at(g, 1.0, 1.0, 1.4, 1.0, 0);  // 0.40 m ahead of the centre: 0.13 m of travel left
  const GridPose pose{1.0, 1.0, 0.0};
  const double limit = g.speed_limit_mm_s(pose, 250.0, 0.0, 100000);
  CHECK(limit < 250.0);
  CHECK(limit > 0.0);
  // Latency travel plus braking distance fit in the free travel.
  const double free_mm = g.free_travel_m(pose, 250.0, 0.0, 100000) * 1000.0;
  CHECK(free_mm <= 400.0 - (kRadiusMm + config.guard_margin_mm) + 1e-6);
  CHECK(limit * config.latency_s + limit * limit / (2.0 * config.deceleration_mm_s2) <= free_mm + 1e-6);
  // Closer still: no forward motion at all.
  echo_at(g, 1.0, 1.0, 1.0 + (kRadiusMm + config.guard_margin_mm) * 1e-3 + 0.005, 1.0, 100000);
  CHECK(g.speed_limit_mm_s(pose, 250.0, 0.0, 100000) == Approx(0.0).margin(1e-9));
}

TEST_CASE("Proximity guard: a point beside the straight line matters only on an arc that bends towards it",
          "[core][guard]") {
  auto g = guard_with();
  // 0.4 m ahead and 0.08 m beyond the guard radius to the robot's left
  // (y down: left is -y when facing +x).
  const double guard_radius_m = (kRadiusMm + ProximityGuardConfig{}.guard_margin_mm) * 1e-3;
  echo_at(g, 1.0, 1.0, 1.4, 1.0 - (guard_radius_m + 0.08), 0);
  const GridPose pose{1.0, 1.0, 0.0};
  const double horizon_m = ProximityGuardConfig{}.horizon_m;
  CHECK(g.free_travel_m(pose, 200.0, 0.0, 0) == Approx(horizon_m));
  // Turning left (counter-clockwise, positive RVEL) bends the arc into it.
  CHECK(g.free_travel_m(pose, 200.0, 40.0, 0) < 0.3);
  // Turning right bends away.
  CHECK(g.free_travel_m(pose, 200.0, -40.0, 0) == Approx(horizon_m));
  // Nearer on the same side, the left arc must slow down; the straight line need not.
  echo_at(g, 1.0, 1.0, 1.2, 1.0 - (guard_radius_m + 0.03), 0);
  CHECK(g.speed_limit_mm_s(pose, 250.0, 40.0, 0) < 250.0);
  CHECK(g.speed_limit_mm_s(pose, 250.0, 0.0, 0) == Approx(250.0));
}

TEST_CASE("Proximity guard: moving away from an echo the disc already overlaps is allowed", "[core][guard]") {
  auto g = guard_with();
  echo_at(g, 1.0, 1.0, 0.8, 1.0, 0);   // 0.2 m behind: inside the disc
  const GridPose pose{1.0, 1.0, 0.0};  // facing away from it
  CHECK(g.speed_limit_mm_s(pose, 250.0, 0.0, 0) == Approx(250.0));
  const GridPose facing{1.0, 1.0, 3.14159265358979};
  CHECK(g.speed_limit_mm_s(facing, 250.0, 0.0, 0) == Approx(0.0).margin(1e-9));
}

TEST_CASE("Proximity guard: echoes are forgotten after keep_us and the oldest goes first when full", "[core][guard]") {
  ProximityGuardConfig config;
  config.keep_us = 1000000;
  ProximityGuard<4> g;
  g.configure(config, kRadiusMm);
  const GridPose pose{1.0, 1.0, 0.0};
  echo_at(g, 1.0, 1.0, 1.3, 1.0, 0);
  CHECK(g.speed_limit_mm_s(pose, 250.0, 0.0, 999999) < 100.0);
  CHECK(g.speed_limit_mm_s(pose, 250.0, 0.0, 1000001) == Approx(250.0));
  // Four echoes out of the way (0.6 m and more to the side) push the near
  // one out of a 4-echo memory.
  g.clear();
  echo_at(g, 1.0, 1.0, 1.3, 1.0, 0);
  CHECK(g.speed_limit_mm_s(pose, 250.0, 0.0, 0) < 100.0);
  for (int k = 0; k < 4; ++k) echo_at(g, 1.0, 1.0, 1.0, 1.6 + k * 0.1, 0);
  CHECK(g.size() == 4);
  CHECK(g.speed_limit_mm_s(pose, 250.0, 0.0, 0) == Approx(250.0));
  // Echoes beyond the kept range are not stored.
  g.clear();
  g.add_echo(1.0, 1.0, 1.0, 0.0, config.max_echo_range_mm + 1.0, 0);
  CHECK(g.size() == 0);
}

// The law itself: a robot that obeys the limit every 0.1 s tick, with the
// limit reaching the wheels after the latency and the wheels braking at
// the deceleration, never brings its disc inside the guard radius of a
// remembered echo, whatever its speed and arc.
TEST_CASE("Proximity guard: obeying the limit keeps the disc out of the guard radius", "[core][guard][property]") {
  ProximityGuardConfig config;
  const double guard_m = (kRadiusMm + config.guard_margin_mm) * 1e-3;
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int stopped_runs = 0;
  for (int trial = 0; trial < 300; ++trial) {
    ProximityGuard<8> g;
    g.configure(config, kRadiusMm);
    // One obstacle point 0.35-1.5 m away within +-60 degrees of the heading.
    const double bearing = (unit(rng) - 0.5) * 2.1;
    const double dist = 0.35 + unit(rng) * 1.15;
    const double ox = 5.0 + dist * std::cos(bearing), oy = 5.0 + dist * std::sin(bearing);
    echo_at(g, 5.0, 5.0, ox, oy, 0);
    const double rotation_deg_s = (unit(rng) - 0.5) * 60.0;
    double x = 5.0, y = 5.0, heading = 0.0, v = 250.0 * unit(rng);
    double commanded = v, delayed = v;
    double closest = 1e9;
    for (int tick = 0; tick < 100; ++tick) {
      // The limit computed this tick reaches the wheels one tick later
      // (the latency is 0.25 s: the check covers it).
      delayed = commanded;
      commanded = g.speed_limit_mm_s(GridPose{x, y, heading}, 250.0, rotation_deg_s, 0);
      for (int sub = 0; sub < 10; ++sub) {
        const double dt = 0.01;
        const double target = delayed;
        if (v > target) v = std::max(target, v - config.deceleration_mm_s2 * dt);
        if (v < target) v = std::min(target, v + 300.0 * dt);
        heading -= rotation_deg_s * 3.14159265358979 / 180.0 * dt;
        x += v * 1e-3 * dt * std::cos(heading);
        y += v * 1e-3 * dt * std::sin(heading);
        closest = std::min(closest, std::hypot(ox - x, oy - y));
      }
    }
    if (v < 1.0) ++stopped_runs;
    CHECK(closest >= guard_m - 0.005);
  }
  CHECK(stopped_runs > 0);  // some trials did drive at the point
}

namespace {
// A 40 x 40 map of 0.1 m cells with a few obstacle cells.
struct TestMap {
  bool cells[40][40] = {};
  static bool inside(int x, int y) { return x >= 0 && y >= 0 && x < 40 && y < 40; }
  bool occupied(int x, int y) const { return cells[y][x]; }
};
}  // namespace

// The map's obstacle cells beside the robot: a turn that swings the disc
// into one is slowed, sliding past it is not, and a cell ahead is left to
// the echoes and the path (3-cell C-space lets the disc touch one).
TEST_CASE("Proximity guard: map cells beside the robot limit arcs that swing into them", "[core][guard][map]") {
  const auto g = guard_with();
  static TestMap map;
  map = TestMap{};
  // The robot at (1.05, 1.05) facing +x; a wall row at y = 0.7..0.8 (cells
  // y = 7) to its left, from x = 0.5 to 1.6: its disc edge 0.0 m from it.
  for (int x = 5; x <= 15; ++x) map.cells[7][x] = true;
  const GridPose pose{1.05, 1.05, 0.0};
  const double horizon_m = ProximityGuardConfig{}.horizon_m;
  CHECK(g.free_travel_m(pose, 200.0, 0.0, 0, 1e9, &map, 0.1) == Approx(horizon_m));    // slide along it
  CHECK(g.free_travel_m(pose, 200.0, 30.0, 0, 1e9, &map, 0.1) < 0.05);                 // turn left into it
  CHECK(g.free_travel_m(pose, 200.0, -30.0, 0, 1e9, &map, 0.1) == Approx(horizon_m));  // turn right, away
  CHECK(g.speed_limit_mm_s(pose, 250.0, 30.0, 0, &map, 0.1) < 50.0);
  CHECK(g.speed_limit_mm_s(pose, 250.0, 0.0, 0, &map, 0.1) == Approx(250.0));
  // Without the map the echo memory alone sees nothing.
  CHECK(g.speed_limit_mm_s(pose, 250.0, 30.0, 0) == Approx(250.0));
  // A cell straight ahead, 0.1 m from the disc: not the map check's business.
  map = TestMap{};
  map.cells[10][14] = true;
  CHECK(g.speed_limit_mm_s(pose, 250.0, 0.0, 0, &map, 0.1) == Approx(250.0));
}
