// On-line replanning (paper, Section V step 7): obstacles appear and vanish
// between decisions, the planner re-plans with a small sweep budget, and
// steepest ascent must never meet a local maximum in any cycle.
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"
#include "tests/support/oracle.h"
#include "tests/support/path_checks.h"

using namespace safepath;

namespace {
constexpr int kSize = 40;
using FastPlanner = Planner<kSize, kSize>;
using CompactPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact>;
using CompactFpuPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact_fpu>;
}  // namespace

TEMPLATE_TEST_CASE("On-line discovery: no local maxima in any cycle of hundreds of random sequences", "[core][online]",
                   FastPlanner, CompactPlanner, CompactFpuPlanner) {
  auto planner = std::make_unique<TestType>();
  std::size_t cycles = 0;
  std::size_t warm_cycles = 0;
  // Every sequence twice: the paper's sweeps over every reachable cell, and
  // bounded sweeps (a few classes beyond the start's).
  for (std::uint32_t run = 0; run < 600; ++run) {
    const std::uint32_t seed = 1 + run % 300;
    const bool bounded = run >= 300;
    std::mt19937 rng(seed);
    const auto world = seed % 3 == 0 ? posix::maze_map(kSize, kSize, 2, seed)
                                     : posix::random_rectangles_map(kSize, kSize, 12, 9, seed);
    const Cell goal = posix::nearest_free_random(world, rng);
    const Cell start = posix::nearest_free_random(world, rng);
    planner->clear_map();
    posix::GridMap known;  // what the planner has been told, for the oracle
    known.width = known.height = kSize;
    known.blocked.assign(kSize * kSize, 0);
    std::vector<int> hidden;
    for (int i = 0; i < kSize * kSize; ++i) {
      if (world.blocked[static_cast<std::size_t>(i)]) hidden.push_back(i);
    }
    std::shuffle(hidden.begin(), hidden.end(), rng);
    SweepBudget budget;
    budget.sweeps = 1 + seed % 2;
    if (bounded) budget.classes_beyond_start = seed % 6;
    for (int cycle = 0; cycle < 12; ++cycle) {
      // Reveal a batch of obstacles; sometimes remove some (sensor noise),
      // sometimes change nothing (warm start).
      const int action = static_cast<int>(rng() % 4);
      if (action <= 1 && !hidden.empty()) {
        const std::size_t batch = std::min<std::size_t>(hidden.size(), 1 + rng() % 40);
        for (std::size_t k = 0; k < batch; ++k) {
          const int i = hidden.back();
          hidden.pop_back();
          planner->set_obstacle(Cell{i % kSize, i / kSize}, true);
          known.blocked[static_cast<std::size_t>(i)] = 1;
        }
      } else if (action == 2) {
        for (int k = 0; k < 5; ++k) {
          const int i = static_cast<int>(rng() % (kSize * kSize));
          if (known.blocked[static_cast<std::size_t>(i)]) {
            planner->set_obstacle(Cell{i % kSize, i / kSize}, false);
            known.blocked[static_cast<std::size_t>(i)] = 0;
            hidden.push_back(i);
          }
        }
      } else {
        ++warm_cycles;
      }
      const PlanStatus status = planner->plan(start, goal, budget);
      const bool reachable = std::isfinite(test::dijkstra_octile(known, start.x, start.y, goal.x, goal.y));
      INFO("seed " << seed << " bounded " << bounded << " cycle " << cycle << " status " << to_string(status));
      if (known.is_blocked(start.x, start.y)) {
        REQUIRE(status == PlanStatus::start_blocked);
      } else if (known.is_blocked(goal.x, goal.y)) {
        REQUIRE(status == PlanStatus::goal_blocked);
      } else {
        REQUIRE((status == PlanStatus::ok) == reachable);
      }
      if (status == PlanStatus::ok) {
        REQUIRE(planner->count_cells_without_ascent() == 0);
        REQUIRE(test::path_problem(*planner, known, start, goal).empty());
      }
      REQUIRE_FALSE(planner->ascent_failed());
      ++cycles;
    }
  }
  CHECK(cycles == 7200);
  CHECK(warm_cycles > 1000);
}

TEST_CASE("Warm start keeps improving the field when the map is unchanged", "[core][online]") {
  auto planner = std::make_unique<Planner<kSize, kSize>>();
  const auto world = posix::rooms_map(kSize, kSize, 9, 2, 5);
  posix::load_obstacles(*planner, world);
  const Cell goal = posix::nearest_free(world, 38, 38);
  const auto dist = test::bfs4(world, goal.x, goal.y);
  Cell start = goal;  // the reachable cell farthest from the goal
  for (int i = 0; i < kSize * kSize; ++i) {
    if (dist[static_cast<std::size_t>(i)] > dist[static_cast<std::size_t>(start.y * kSize + start.x)])
      start = Cell{i % kSize, i / kSize};
  }
  REQUIRE(dist[static_cast<std::size_t>(start.y * kSize + start.x)] > 30);
  SweepBudget one;
  one.sweeps = 1;
  REQUIRE(planner->plan(start, goal, one) == PlanStatus::ok);
  const double after_one = planner->log_potential(start);
  REQUIRE(planner->plan(start, goal, one) == PlanStatus::ok);
  CHECK(planner->field_sweeps() == 2);  // continued, not restarted
  CHECK(planner->log_potential(start) >= after_one);
  // A new obstacle forces a cold restart.
  planner->set_obstacle(posix::nearest_free(world, 20, 20), true);
  REQUIRE(planner->plan(start, goal, one) != PlanStatus::bad_params);
  CHECK(planner->field_sweeps() <= 1);
}

// Cells the robot's centre has stood in (set_proven) are never grown into
// C-space, so a narrow passage it came through stays open however the
// walls beside it are re-mapped; an obstacle there still blocks. With them,
// on-line, the field keeps no local maxima on every layout.
TEMPLATE_TEST_CASE("Proven cells: never grown, still blocked by an obstacle, no local maxima on-line",
                   "[core][online][proven]", FastPlanner, CompactPlanner, CompactFpuPlanner) {
  auto planner = std::make_unique<TestType>();
  HnnParams params;
  params.robot_radius_cells = 3.0;
  REQUIRE(planner->set_params(params) == ParamCheck::ok);
  // A wall across the map with a gap 4 cells wide (x 18..21): closed in
  // C-space for radius 3.
  planner->clear_map();
  for (int x = 0; x < kSize; ++x) {
    if (x < 18 || x > 21) planner->set_obstacle(Cell{x, 20}, true);
  }
  const Cell start{19, 5}, goal{19, 35};
  CHECK(planner->plan(start, goal, SweepBudget{}) == PlanStatus::no_path);
  // The robot's centre went through the gap along x = 19..20.
  for (int y = 0; y < kSize; ++y) {
    planner->set_proven(Cell{19, y});
    planner->set_proven(Cell{20, y});
  }
  CHECK(planner->proven(Cell{19, 20}));
  REQUIRE(planner->plan(start, goal, SweepBudget{}) == PlanStatus::ok);
  CHECK(planner->count_cells_without_ascent() == 0);
  // An obstacle on a proven cell blocks it; the gap's other proven column remains.
  planner->set_obstacle(Cell{19, 20}, true);
  REQUIRE(planner->plan(start, goal, SweepBudget{}) == PlanStatus::ok);
  CHECK(planner->blocked(Cell{19, 20}));
  CHECK_FALSE(planner->blocked(Cell{20, 20}));
  CHECK(planner->count_cells_without_ascent() == 0);
  // On-line: random obstacles appear and vanish around the proven column,
  // with one or two bounded sweeps per decision.
  std::mt19937 rng(20261218);
  SweepBudget budget;
  for (int cycle = 0; cycle < 200; ++cycle) {
    budget.sweeps = 1 + cycle % 2;
    budget.classes_beyond_start = cycle % 5;
    const Cell c{static_cast<int>(rng() % kSize), static_cast<int>(rng() % kSize)};
    if (c.x == 20 || (c.x == start.x && c.y == start.y) || (c.x == goal.x && c.y == goal.y)) continue;
    planner->set_obstacle(c, rng() % 3 != 0);
    const PlanStatus status = planner->plan(start, goal, budget);
    INFO("cycle " << cycle);
    REQUIRE((status == PlanStatus::ok || status == PlanStatus::no_path));
    if (status == PlanStatus::ok) REQUIRE(planner->count_cells_without_ascent() == 0);
    REQUIRE_FALSE(planner->ascent_failed());
  }
  planner->clear_map();
  CHECK_FALSE(planner->proven(Cell{19, 20}));
}
