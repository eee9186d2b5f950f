// The speed near unseen space: the robot may drive towards a cell nothing
// has shown free only as fast as it could stop before its grown disc comes
// nearer, and never slower than the configured floor; seen and trail cells
// do not limit it, nor does motion away from an unseen cell.
#include <cmath>
#include <random>

#include "core/nav/occupancy_grid.h"
#include "core/nav/unseen_space.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {

constexpr double kRadiusMm = 250.0;
constexpr double kCellM = 0.1;
constexpr double kLatencyS = 0.25;
constexpr double kDecelMmS2 = 300.0;

// A 40 x 40 map whose cells are all seen free but those marked unseen.
struct TestMap {
  bool unseen[40][40] = {};
  static bool inside(int x, int y) { return x >= 0 && y >= 0 && x < 40 && y < 40; }
  bool seen_free(int x, int y) const { return !unseen[y][x]; }
};

double limit(const TestMap& map, const GridPose& pose, double speed_mm_s, double rotation_deg_s = 0.0,
             const UnseenSpaceConfig& config = UnseenSpaceConfig{}) {
  return UnseenSpaceLimit::speed_limit_mm_s(map, pose, speed_mm_s, rotation_deg_s, kCellM, kRadiusMm, config, kLatencyS,
                                            kDecelMmS2);
}

double stopping_mm(double v) { return v * kLatencyS + v * v / (2.0 * kDecelMmS2); }

// The nearest point of cell (x, y)'s square to (px, py), in metres.
double square_distance_m(double px, double py, int x, int y) {
  const double ex = std::fmax(0.0, std::fabs(px - (x + 0.5) * kCellM) - 0.5 * kCellM);
  const double ey = std::fmax(0.0, std::fabs(py - (y + 0.5) * kCellM) - 0.5 * kCellM);
  return std::hypot(ex, ey);
}

}  // namespace

TEST_CASE("Unseen space: all seen, nothing limited", "[core][unseen]") {
  const TestMap map;
  CHECK(limit(map, GridPose{2.0, 2.0, 0.0}, 250.0) == Approx(250.0));
  CHECK(limit(map, GridPose{2.0, 2.0, 0.0}, 250.0, 40.0) == Approx(250.0));
}

TEST_CASE("Unseen space: a cell ahead within the stopping distance slows the robot, never below the floor",
          "[core][unseen]") {
  const UnseenSpaceConfig config;
  REQUIRE(config.speed_mm_s == Approx(100.0));
  const GridPose pose{2.0, 2.05, 0.0};  // facing +x along row 20
  // The grown disc (0.30 m) reaches x = 2.30 now; a cell from 2.40 m is 0.10 m of travel away.
  TestMap map;
  map.unseen[20][24] = true;
  const double v = limit(map, pose, 250.0);
  CHECK(v < 250.0);
  CHECK(v >= config.speed_mm_s);
  // It can stop within the travel the sampled arc leaves before the grown disc meets the cell.
  CHECK(stopping_mm(v) <= 100.0 + 1e-6);
  // Nearer still: the floor, not a stop (exploring drives into unseen space).
  TestMap near;
  near.unseen[20][23] = true;
  CHECK(limit(near, pose, 250.0) == Approx(config.speed_mm_s));
  // Beyond the stopping distance at full speed (0.17 m of travel): no limit.
  TestMap far;
  far.unseen[20][27] = true;
  CHECK(limit(far, pose, 250.0) == Approx(250.0));
  // Below the floor already: unchanged.
  CHECK(limit(near, pose, 80.0) == Approx(80.0));
  // Off: no limit.
  UnseenSpaceConfig off;
  off.speed_mm_s = 0.0;
  CHECK(limit(near, pose, 250.0, 0.0, off) == Approx(250.0));
}

TEST_CASE("Unseen space: a cell behind or beside, which the motion does not approach, does not limit",
          "[core][unseen]") {
  const GridPose pose{2.0, 2.05, 0.0};
  TestMap behind;
  behind.unseen[20][17] = true;  // its square 0.20 m behind the centre, inside the grown disc
  CHECK(limit(behind, pose, 250.0) == Approx(250.0));
  // Level with the centre 0.28 m to the side: driving straight on keeps the distance, then gains.
  TestMap beside;
  beside.unseen[23][20] = true;  // y from 2.30: 0.25 m from the centre's row
  CHECK(limit(beside, pose, 250.0) == Approx(250.0));
  // Turning towards it at speed approaches it: limited.
  CHECK(limit(beside, pose, 250.0, -60.0) < 250.0);
}

TEST_CASE("Unseen space: the limit holds on every arc (property)", "[core][unseen][property]") {
  std::mt19937 rng(1223);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const UnseenSpaceConfig config;
  const double reach_m = (kRadiusMm + config.margin_mm) * 1e-3;
  int limited = 0;
  for (int trial = 0; trial < 300; ++trial) {
    TestMap map;
    const GridPose pose{1.5 + unit(rng), 1.5 + unit(rng), (unit(rng) * 2.0 - 1.0) * kPiValue};
    for (int k = 0; k < 12; ++k) {
      const int x = 10 + static_cast<int>(unit(rng) * 20), y = 10 + static_cast<int>(unit(rng) * 20);
      // The cells whose centres lie under the body are seen free (HimmGrid::mark_body).
      if (std::hypot((x + 0.5) * kCellM - pose.x_m, (y + 0.5) * kCellM - pose.y_m) <= kRadiusMm * 1e-3) continue;
      map.unseen[y][x] = true;
    }
    const double speed = 120.0 + unit(rng) * 280.0;
    const double rotation = (unit(rng) * 2.0 - 1.0) * 60.0;
    const double v = limit(map, pose, speed, rotation);
    REQUIRE(v <= speed + 1e-9);
    REQUIRE(v >= config.speed_mm_s - 1e-9);
    if (v < speed) ++limited;
    if (v <= config.speed_mm_s + 1e-9) continue;
    // Drive the arc at the limited speed for its stopping distance (an
    // independent walk, 1 mm steps): the grown disc never comes nearer an
    // unseen cell than it stood, once within the reach, but for what an
    // approach between two samples can gain (unseen_space.h; plus 1 mm of
    // the walks' difference). The limited arc is the commanded speed's arc
    // (the rule samples that one).
    const double kappa = -rotation * kPiValue / 180.0 / (speed * 1e-3);
    const double travel_m = stopping_mm(v) * 1e-3 - config.step_m;  // the walk's resolution
    double x = pose.x_m, y = pose.y_m, h = pose.heading_rad;
    for (double s = 0.0; s < travel_m; s += 0.001) {
      x += std::cos(h) * 0.001;
      y += std::sin(h) * 0.001;
      h += kappa * 0.001;
      for (int cy = 0; cy < 40; ++cy) {
        for (int cx = 0; cx < 40; ++cx) {
          if (!map.unseen[cy][cx]) continue;
          const double d = square_distance_m(x, y, cx, cy);
          const double from = square_distance_m(pose.x_m, pose.y_m, cx, cy);
          const double between_samples = 0.25 * config.step_m * config.step_m / (2.0 * from);
          if (d < reach_m - 1e-3) REQUIRE(d >= from - between_samples - 1e-3);
        }
      }
    }
  }
  CHECK(limited > 30);  // the property was exercised
}

TEST_CASE("HIMM: seen free are the cells an echo's ray crossed and the robot's body covered", "[core][himm][unseen]") {
  auto ignore = [](int, int) {};
  HimmGrid<30, 10> g;
  CHECK_FALSE(g.seen_free(5, 5));
  // A reading without an echo proves nothing: a wall met at a shallow angle answers so.
  g.update(0.5, 5.5, 0.0, 15.0, 15.0, ignore);
  for (int x = 0; x < 15; ++x) CHECK_FALSE(g.seen_free(x, 5));
  // An echo at 9.5 cells: the cells before it are seen free, the hit cell is not.
  g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);
  for (int x = 0; x < 10; ++x) CHECK(g.seen_free(x, 5));
  CHECK_FALSE(g.seen_free(10, 5));
  // Raised by an echo later: no longer seen free, and the certainty is unaffected by the flag.
  g.update(0.5, 5.5, 0.0, 5.5, 15.0, ignore);  // the hit in cell 6
  CHECK_FALSE(g.seen_free(6, 5));
  CHECK(g.certainty(6, 5) == 3);
  // An echo from beyond crosses it: seen free only once no certainty is left.
  for (int k = 0; k < 2; ++k) {
    g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);
    CHECK_FALSE(g.seen_free(6, 5));
  }
  g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);
  CHECK(g.certainty(6, 5) == 0);
  CHECK(g.seen_free(6, 5));
  for (int k = 0; k < 10; ++k) g.update(0.5, 5.5, 0.0, 5.5, 15.0, ignore);
  CHECK(g.certainty(6, 5) == 15);
  CHECK(g.occupied(6, 5));
  CHECK_FALSE(g.seen_free(6, 5));
  // The body covers cells whose centres lie inside its disc: free and seen.
  g.mark_body(20.5, 5.5, 2.5, ignore);
  CHECK(g.seen_free(20, 5));
  CHECK(g.seen_free(22, 5));
  CHECK_FALSE(g.seen_free(23, 5));
  CHECK(g.certainty(20, 5) == 0);
}
