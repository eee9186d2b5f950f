// The unknown-space weight (HnnParams::ku): cells the robot has not proven
// cost about (1 + ku) times as much. The guarantees must hold as with the
// paper's weights: no local maxima after 1 and 2 sweeps and at
// convergence, a path exactly when one exists; with everything proven the
// weights are the paper's, so ks = 0 still gives shortest paths. On every
// layout: the compact ones have the weights when built with UnknownCost
// (the firmware images are not, and refuse ku > 0).
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"
#include "tests/support/generated_maps.h"
#include "tests/support/oracle.h"
#include "tests/support/path_checks.h"

using namespace safepath;

namespace {

constexpr int kSize = 48;
using FastPlanner = Planner<kSize, kSize>;
using CompactPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact>;
using CompactFpuPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact_fpu>;
using CompactKuPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact, true>;
using CompactFpuKuPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact_fpu, true>;

// A robot's trail: random walks over free cells, each cell proven.
template <typename P>
void prove_random_trails(P& planner, const posix::GridMap& map, std::mt19937& rng) {
  for (int walk = 0; walk < 3; ++walk) {
    Cell c = posix::nearest_free(map, static_cast<int>(rng() % static_cast<unsigned>(map.width)),
                                 static_cast<int>(rng() % static_cast<unsigned>(map.height)));
    if (c.x < 0) continue;
    for (int step = 0; step < 4 * map.width; ++step) {
      planner.set_proven(c);
      const int k = static_cast<int>(rng() % 8);
      const Cell next{c.x + test::kDx[k], c.y + test::kDy[k]};
      if (next.x >= 0 && next.y >= 0 && next.x < map.width && next.y < map.height && !map.is_blocked(next.x, next.y))
        c = next;
    }
  }
}

}  // namespace

TEMPLATE_TEST_CASE("Unknown-space weights: compact planners refuse them and keep the paper's weights",
                   "[core][planner][unknown]", CompactPlanner, CompactFpuPlanner) {
  auto planner = std::make_unique<TestType>();
  HnnParams params;
  params.ku = 1.0;
  CHECK(planner->set_params(params) == ParamCheck::ku_unsupported);
  CHECK(planner->plan(Cell{1, 1}, Cell{5, 5}, SweepBudget{}) == PlanStatus::bad_params);
  params.ku = 0.0;
  CHECK(planner->set_params(params) == ParamCheck::ok);
}

TEMPLATE_TEST_CASE("Unknown-space weights: no local maxima after 1, 2 sweeps and convergence, path iff reachable",
                   "[core][planner][unknown]", FastPlanner, CompactKuPlanner, CompactFpuKuPlanner) {
  auto planner = std::make_unique<TestType>();
  std::mt19937 rng(7);
  int with_path = 0;
  for (std::uint32_t seed = 1; seed <= 90; ++seed) {
    HnnParams params;
    params.ku = seed % 3 == 0 ? 0.5 : (seed % 3 == 1 ? 1.0 : 3.0);
    params.ks = seed % 2 == 0 ? 5.0 : 0.0;
    REQUIRE(planner->set_params(params) == ParamCheck::ok);
    const auto map = test::generated_map(seed, kSize);
    posix::load_obstacles(*planner, map);
    prove_random_trails(*planner, map, rng);
    for (int q = 0; q < 3; ++q) {
      const Cell start = test::random_free_cell(map, rng);
      const Cell goal = test::random_free_cell(map, rng);
      if (start.x < 0 || goal.x < 0) continue;
      const bool reachable = std::isfinite(test::dijkstra_octile(map, start.x, start.y, goal.x, goal.y));
      for (int mode = 0; mode < 3; ++mode) {
        SweepBudget budget;
        budget.sweeps = mode == 0 ? 1 : 2;
        budget.until_converged = mode == 2;
        const PlanStatus status = planner->plan(start, goal, budget);
        INFO("seed " << seed << " ku " << params.ku << " mode " << mode);
        REQUIRE((status == PlanStatus::ok) == reachable);
        REQUIRE_FALSE(planner->ascent_failed());
        if (!reachable) continue;
        REQUIRE(planner->count_cells_without_ascent() == 0);
        REQUIRE(test::path_problem(*planner, map, start, goal).empty());
      }
      with_path += reachable ? 1 : 0;
    }
  }
  CHECK(with_path > 150);
}

TEMPLATE_TEST_CASE("Unknown-space weights: with every cell proven, ks = 0 paths are the paper's shortest ones",
                   "[core][planner][unknown]", FastPlanner, CompactKuPlanner, CompactFpuKuPlanner) {
  auto known = std::make_unique<TestType>();
  auto paper = std::make_unique<TestType>();
  HnnParams params;
  params.ks = 0.0;
  REQUIRE(paper->set_params(params) == ParamCheck::ok);
  params.ku = 1.0;
  REQUIRE(known->set_params(params) == ParamCheck::ok);
  SweepBudget budget;
  budget.until_converged = true;
  std::vector<double> ratios;
  for (std::uint32_t seed = 1; seed <= 120; ++seed) {
    const auto map = test::generated_map(seed, kSize);
    posix::load_obstacles(*known, map);
    posix::load_obstacles(*paper, map);
    for (int y = 0; y < map.height; ++y)
      for (int x = 0; x < map.width; ++x) known->set_proven(Cell{x, y});
    const Cell start = posix::nearest_free(map, 1, 1);
    const Cell goal = posix::nearest_free(map, map.width - 2, map.height - 2);
    const double optimal = test::dijkstra_octile(map, start.x, start.y, goal.x, goal.y);
    if (!std::isfinite(optimal) || optimal < 1.0) continue;
    REQUIRE(paper->plan(start, goal, budget) == PlanStatus::ok);
    REQUIRE(known->plan(start, goal, budget) == PlanStatus::ok);
    INFO("seed " << seed);
    REQUIRE(known->path().size() == paper->path().size());
    for (std::size_t i = 0; i < known->path().size(); ++i) REQUIRE(known->path_cell(i) == paper->path_cell(i));
    ratios.push_back(known->path_length() / optimal);
  }
  REQUIRE(ratios.size() > 60);
  std::sort(ratios.begin(), ratios.end());
  INFO("median " << ratios[ratios.size() / 2]);
  CHECK(ratios.front() >= 1.0 - 1e-9);
  CHECK(ratios[ratios.size() / 2] <= 1.005);
}

// Two ways round a block: the southern one shorter, the northern one the
// robot's trail. The trail wins when unknown space costs double, not when
// it costs nothing or only a little more than the detour saves.
TEMPLATE_TEST_CASE("Unknown-space weights: a way through proven cells beats a shorter one through unknown space",
                   "[core][planner][unknown]", FastPlanner, CompactKuPlanner, CompactFpuKuPlanner) {
  auto planner = std::make_unique<TestType>();
  const Cell start{3, 20}, goal{36, 20};
  const auto north_of_block = [&](double ku) {
    HnnParams params;
    params.ks = 0.0;
    params.ku = ku;
    REQUIRE(planner->set_params(params) == ParamCheck::ok);
    planner->resize(40, 40);
    for (int y = 8; y <= 27; ++y)
      for (int x = 10; x <= 29; ++x) planner->set_obstacle(Cell{x, y}, true);
    // The trail: up from the start, along y = 5 and down to the goal.
    for (int y = 5; y <= 20; ++y) {
      planner->set_proven(Cell{start.x, y});
      planner->set_proven(Cell{goal.x, y});
    }
    for (int x = start.x; x <= goal.x; ++x) planner->set_proven(Cell{x, 5});
    SweepBudget budget;
    budget.until_converged = true;
    REQUIRE(planner->plan(start, goal, budget) == PlanStatus::ok);
    REQUIRE(planner->count_cells_without_ascent() == 0);
    bool north = false;
    for (std::size_t i = 0; i < planner->path().size(); ++i) north = north || planner->path_cell(i).y < 8;
    return north;
  };
  CHECK_FALSE(north_of_block(0.0));
  CHECK_FALSE(north_of_block(0.05));
  CHECK(north_of_block(1.0));
  CHECK(north_of_block(3.0));
}
