// The paged-float field (core/plan/hnn_field_paged.h) keeps its pages and trust
// bits across decisions and map edits; a stale page read as trusted would
// be off by 2^192. These tests compare a long-lived planner, after every
// burst of edits, with a fresh one on the same map.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "core/plan/planner.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {

constexpr int kSize = 40;
using PagedPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact_fpu>;

HnnParams steep_params() {
  HnnParams params;
  params.A = 256.0;  // x spans several pages on a 40 x 40 map
  return params;
}

// Largest |log2 x_a - log2 x_b| over the map; infinity when one is 0 and
// the other not.
double largest_log2_gap(const PagedPlanner& a, const PagedPlanner& b) {
  double gap = 0.0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const ExtFloat xa = a.potential(Cell{x, y});
      const ExtFloat xb = b.potential(Cell{x, y});
      if (xa.is_zero() != xb.is_zero()) return HUGE_VAL;
      if (!xa.is_zero()) gap = std::max(gap, std::fabs(xa.log2() - xb.log2()));
    }
  }
  return gap;
}

}  // namespace

TEST_CASE("Paged field: after edits and goal changes its converged field equals a fresh planner's",
          "[core][hnn][paged]") {
  auto kept = std::make_unique<PagedPlanner>();
  auto fresh = std::make_unique<PagedPlanner>();
  REQUIRE(kept->set_params(steep_params()) == ParamCheck::ok);
  REQUIRE(fresh->set_params(steep_params()) == ParamCheck::ok);
  std::mt19937 random(11);
  std::uniform_int_distribution<int> coordinate(0, kSize - 1);
  bool obstacles[kSize][kSize] = {};
  SweepBudget converge;
  converge.until_converged = true;
  converge.tolerance = 1e-7f;
  Cell goal{kSize - 3, kSize - 3};
  double widest_span = 0.0;
  int compared = 0;
  for (int step = 0; step < 60; ++step) {
    // A burst of edits: walls appear and vanish (both warm and cold
    // restarts), sometimes a new goal.
    for (int e = 0; e < 12; ++e) {
      const Cell c{coordinate(random), coordinate(random)};
      obstacles[c.y][c.x] = !obstacles[c.y][c.x];
      REQUIRE(kept->set_obstacle(c, obstacles[c.y][c.x]));
    }
    if (step % 7 == 6) goal = Cell{coordinate(random), coordinate(random)};
    const Cell start{1, 1};
    if (obstacles[goal.y][goal.x] || obstacles[start.y][start.x]) continue;
    fresh->clear_map();
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        if (obstacles[y][x]) REQUIRE(fresh->set_obstacle(Cell{x, y}, true));
      }
    }
    // Two sweeps first (pages set by a partial field), then convergence.
    const PlanStatus partial = kept->plan(start, goal, SweepBudget{});
    const PlanStatus status = kept->plan(start, goal, converge);
    REQUIRE(partial == status);
    REQUIRE(fresh->plan(start, goal, converge) == status);
    if (status != PlanStatus::ok) continue;
    INFO("step " << step);
    CHECK(kept->count_cells_without_ascent() == 0);
    CHECK(largest_log2_gap(*kept, *fresh) < 1e-3);
    widest_span = std::max(widest_span, kept->potential(goal).log2() - kept->potential(start).log2());
    ++compared;
  }
  CHECK(compared > 30);
  CHECK(widest_span > 2 * 192.0);  // at least three pages were in use
}
