#include <algorithm>
#include <cmath>
#include <random>

#include "core/nav/occupancy_grid.h"
#include "tests/support/catch.h"

using safepath::Evidence;
using safepath::HimmGrid;

namespace {
auto ignore = [](int, int) {};

// The sum of f(x, y) over every cell of the 40 x 40 grid.
template <typename F>
int sum_over_40(F&& f) {
  int sum = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) sum += f(x, y);
  return sum;
}
}  // namespace

TEST_CASE("HIMM: +3 at the range cell on the axis, -1 along the axis before it", "[core][himm]") {
  HimmGrid<30, 10> g;
  for (int x = 2; x < 10; ++x) {
    for (int k = 0; k < 2; ++k) g.update(0.5, 5.5, 0.0, 20.0, 25.0, ignore);  // pre-load the axis: nothing
  }
  // Raise cells 3..8 on the axis once by hand through an echo each.
  g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);  // echo at 9.5 cells: the hit lies in cell 10 (half a cell beyond)
  CHECK(g.certainty(10, 5) == 3);
  CHECK(g.certainty(9, 5) == 0);
  g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);
  CHECK(g.certainty(10, 5) == 6);
  // An echo further away lowers the cell it passes through.
  g.update(0.5, 5.5, 0.0, 14.5, 15.0, ignore);
  CHECK(g.certainty(10, 5) == 5);
  CHECK(g.certainty(15, 5) == 3);
}

// The default threshold: a single stray echo never makes an obstacle, a
// second echo in the same cell does, and so does one echo beside a cell
// already heard (a wall end heard once beside its wall).
TEST_CASE("HIMM: one echo on a lone cell is no obstacle, two are, and so is one beside a heard cell", "[core][himm]") {
  const safepath::HimmConfig config;
  REQUIRE(config.obstacle_threshold == 4);
  HimmGrid<30, 10> g;
  g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);  // the hit lies in cell (10, 5)
  CHECK(g.certainty(10, 5) == 3);
  CHECK_FALSE(g.occupied(10, 5));
  g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);
  CHECK(g.occupied(10, 5));
  // One echo in the next row, beside (10, 5): 3 + 6 / 2 = 6.
  g.update(0.5, 6.5, 0.0, 9.5, 15.0, ignore);
  CHECK(g.occupied(10, 6));
  // A lone echo far from both stays below the threshold.
  g.update(0.5, 2.5, 0.0, 19.5, 25.0, ignore);
  CHECK(g.certainty(20, 2) == 3);
  CHECK_FALSE(g.occupied(20, 2));
}

TEST_CASE("HIMM growth-rate operator adds half of each neighbour and clips at 15", "[core][himm]") {
  HimmGrid<20, 20> g;
  for (int k = 0; k < 3; ++k) g.update(0.5, 10.5, 0.0, 9.5, 15.0, ignore);  // cell (10,10) -> 3, 3+3, ...
  const int centre = g.certainty(10, 10);
  // A hit next to it: 0 + 3 + centre / 2.
  g.update(0.5, 11.5, 0.0, 9.5, 15.0, ignore);
  CHECK(g.certainty(10, 11) == 3 + centre / 2);
  for (int k = 0; k < 20; ++k) g.update(0.5, 10.5, 0.0, 9.5, 15.0, ignore);
  CHECK(g.certainty(10, 10) == 15);
}

TEST_CASE("HIMM: readings at or beyond the limit clear but mark nothing, the robot's cells stay free", "[core][himm]") {
  HimmGrid<30, 10> g;
  int flips = 0;
  auto count = [&flips](int, int) { ++flips; };
  for (int k = 0; k < 4; ++k) g.update(0.5, 5.5, 0.0, 9.5, 15.0, count);
  CHECK(g.occupied(10, 5));
  CHECK(flips == 1);
  g.update(0.5, 5.5, 0.0, 15.0, 15.0, count);  // at the limit: no mark at 15, and 10 is lowered
  CHECK(g.certainty(15, 5) == 0);
  CHECK(g.certainty(10, 5) == 11);
  g.clear_disc(10.5, 5.5, 2.5, count);  // the robot drove there
  CHECK(g.certainty(10, 5) == 0);
  CHECK_FALSE(g.occupied(10, 5));
  CHECK(flips == 2);
}

// The robot's trail: cells its body covered are verified free; no sequence
// of readings raises them again, while the certainty beside the trail still
// grows and the trail survives a forgetting disc.
TEST_CASE("HIMM: a trail stays free under any sequence of readings", "[core][himm][trail][property]") {
  static HimmGrid<40, 40> g;
  std::mt19937 rng(1218);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int world = 0; world < 20; ++world) {
    g.clear();
    // A trail: the robot's centre along a random walk, radius 2.5 cells.
    double cx = 20.0, cy = 20.0;
    for (int step = 0; step < 30; ++step) {
      cx = std::clamp(cx + (unit(rng) - 0.5) * 2.0, 4.0, 36.0);
      cy = std::clamp(cy + (unit(rng) - 0.5) * 2.0, 4.0, 36.0);
      g.mark_trail(cx, cy, 2.5, ignore);
    }
    const int trail_cells = sum_over_40([](int x, int y) { return g.trail(x, y) ? 1 : 0; });
    REQUIRE(trail_cells > 0);
    // Random readings from anywhere, echoes at any range.
    for (int k = 0; k < 2000; ++k) {
      const double sx = 1.0 + unit(rng) * 38.0, sy = 1.0 + unit(rng) * 38.0;
      const double angle = unit(rng) * 6.283185307179586;
      const double range = unit(rng) * 20.0;
      g.update(sx, sy, angle, range, 15.0, ignore);
    }
    g.clear_disc(20.0, 20.0, 8.0, ignore);  // forgetting keeps the trail
    int raised_on_trail = 0, trail_after = 0, raised_elsewhere = 0;
    for (int y = 0; y < 40; ++y) {
      for (int x = 0; x < 40; ++x) {
        if (g.trail(x, y)) {
          ++trail_after;
          raised_on_trail += g.certainty(x, y) > 0 ? 1 : 0;
        } else {
          raised_elsewhere += g.certainty(x, y) > 0 ? 1 : 0;
        }
      }
    }
    CHECK(trail_after == trail_cells);
    CHECK(raised_on_trail == 0);
    CHECK(raised_elsewhere > 0);  // the readings did mark the rest of the grid
  }
}

TEST_CASE("HIMM: only cells wholly inside the robot's disc join the trail", "[core][himm][trail]") {
  HimmGrid<20, 20> g;
  g.mark_trail(10.0, 10.0, 2.5, ignore);  // centre on a cell corner
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) {
      // Farthest corner of the cell from the centre.
      const double fx = std::max(std::fabs(x - 10.0), std::fabs(x + 1 - 10.0));
      const double fy = std::max(std::fabs(y - 10.0), std::fabs(y + 1 - 10.0));
      if (g.trail(x, y)) CHECK(fx * fx + fy * fy <= 2.5 * 2.5 + 1e-9);
    }
  }
  CHECK(g.trail(9, 9));
  CHECK(g.trail(10, 10));
  CHECK_FALSE(g.trail(12, 10));  // its far corner is 3 cells out
}

// Evidence: a flank of a reading without an echo is weak evidence. A wall
// seen a few times survives any number of them (they still fade the faint
// trace of a stray echo); readings along the axis through it clear it.
TEST_CASE("HIMM: a wall seen k times survives no-echo flank readings", "[core][himm][evidence]") {
  for (int k = 3; k <= 6; ++k) {
    HimmGrid<30, 10> g;
    for (int i = 0; i < k; ++i) g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);  // echoes from cell 10
    REQUIRE(g.occupied(10, 5));
    const int seen = g.certainty(10, 5);
    g.update(0.5, 5.5, 0.0, 1.0, 15.0, ignore);  // a stray echo at cell 2: a faint trace there
    REQUIRE(g.certainty(2, 5) > 0);
    REQUIRE_FALSE(g.occupied(2, 5));
    for (int i = 0; i < 50; ++i) g.clear_ray(0.5, 5.5, 0.0, 15.0, ignore, Evidence::weak);  // flanks through the wall
    CHECK(g.occupied(10, 5));
    CHECK(g.certainty(10, 5) == seen);
    CHECK(g.certainty(2, 5) == 0);  // the trace faded
    g.clear_ray(0.5, 5.5, 0.0, 15.0, ignore, Evidence::direct);
    CHECK(g.certainty(10, 5) == seen - 1);  // direct evidence lowers it
  }
}

TEST_CASE("HIMM: a phantom fades under axis readings through it", "[core][himm][evidence]") {
  for (const double range : {14.5, 15.0}) {  // an echo from beyond it, and none at all
    HimmGrid<30, 10> g;
    for (int i = 0; i < 3; ++i) g.update(0.5, 5.5, 0.0, 9.5, 15.0, ignore);
    REQUIRE(g.occupied(10, 5));
    int flips = 0;
    auto count = [&flips](int, int) { ++flips; };
    int readings = 0;
    while (g.occupied(10, 5) && readings < 30) {
      g.update(0.5, 5.5, 0.0, range, 15.0, count);
      ++readings;
    }
    CHECK_FALSE(g.occupied(10, 5));
    CHECK(flips >= 1);  // cell 10 went free (and was reported)
    CHECK(readings <= 15);
  }
}

// On random worlds and random reading sequences, weak evidence never turns
// an obstacle cell free, while it does lower free cells.
TEST_CASE("HIMM: weak evidence never clears an obstacle", "[core][himm][evidence][property]") {
  static HimmGrid<40, 40> g;
  std::mt19937 rng(1812);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int world = 0; world < 20; ++world) {
    g.clear();
    int weak_rays = 0, weak_clears = 0, lowered = 0;
    for (int k = 0; k < 3000; ++k) {
      const double sx = 1.0 + unit(rng) * 38.0, sy = 1.0 + unit(rng) * 38.0;
      const double angle = unit(rng) * 6.283185307179586;
      const double range = unit(rng) * 20.0;
      if (unit(rng) < 0.5) {
        g.update(sx, sy, angle, range, 15.0, ignore);
        continue;
      }
      ++weak_rays;
      const auto certainty = [](int x, int y) { return static_cast<int>(g.certainty(x, y)); };
      const int before = sum_over_40(certainty);
      g.clear_ray(
          sx, sy, angle, range, [&](int x, int y) { weak_clears += g.occupied(x, y) ? 0 : 1; }, Evidence::weak);
      lowered += sum_over_40(certainty) < before ? 1 : 0;
    }
    const int occupied = sum_over_40([](int x, int y) { return g.occupied(x, y) ? 1 : 0; });
    CHECK(occupied > 0);
    CHECK(weak_rays > 0);
    CHECK(lowered > 0);
    CHECK(weak_clears == 0);
  }
}
