// The keep-out zone (HnnParams::keepout_radius_cells, keepout_strength):
// cells closer than the keep-out radius to an obstacle cost extra but are
// never blocked. The guarantees must hold as with the paper's weights: no
// local maxima after 1 and 2 sweeps and at convergence, a path exactly
// when one exists, on every layout; and the zone must do what it is for:
// keep a path off walls where there is room, and give way where a narrow
// passage is the only short way.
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
using CompactFpuKuPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact_fpu, true>;

// The map with C-space blocked (squared distance to the nearest obstacle
// or outside cell below ceil(radius^2), by the brute-force EDT): a path
// exists there exactly when the planner must find one, zone or not.
posix::GridMap with_cspace_blocked(const posix::GridMap& map, double radius_cells) {
  posix::GridMap grown = map;
  const std::vector<double> dist_sq = test::brute_force_edt(map);
  const double below = std::ceil(radius_cells * radius_cells);
  for (std::size_t i = 0; i < dist_sq.size(); ++i) {
    if (dist_sq[i] < below) grown.blocked[i] = 1;
  }
  return grown;
}

bool reachable(const posix::GridMap& grown, Cell start, Cell goal) {
  if (grown.is_blocked(start.x, start.y) || grown.is_blocked(goal.x, goal.y)) return false;
  return std::isfinite(test::dijkstra_octile(grown, start.x, start.y, goal.x, goal.y));
}

// Plans to convergence on a width x height map whose obstacles
// `place_walls(planner)` sets, with ks = 0 and the given zone; the path's
// cells go to `visit(cell)`.
template <typename P, typename Walls, typename Visit>
void converged_path_with_zone(P& planner, int width, int height, double radius_cells, double strength,
                              Walls place_walls, Cell start, Cell goal, Visit visit) {
  HnnParams params;
  params.ks = 0.0;
  params.keepout_radius_cells = radius_cells;
  params.keepout_strength = strength;
  REQUIRE(planner.set_params(params) == ParamCheck::ok);
  planner.resize(width, height);
  place_walls(planner);
  SweepBudget budget;
  budget.until_converged = true;
  REQUIRE(planner.plan(start, goal, budget) == PlanStatus::ok);
  REQUIRE(planner.count_cells_without_ascent() == 0);
  for (std::size_t i = 0; i < planner.path().size(); ++i) visit(planner.path_cell(i));
}

}  // namespace

TEMPLATE_TEST_CASE("Keep-out zone: no local maxima after 1, 2 sweeps and convergence, path iff reachable",
                   "[core][planner][keepout]", FastPlanner, CompactPlanner, CompactFpuPlanner, CompactFpuKuPlanner) {
  auto planner = std::make_unique<TestType>();
  std::mt19937 rng(11);
  int with_path = 0, without_path = 0;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    HnnParams params;
    params.robot_radius_cells = seed % 2 == 0 ? 1.0 : 1.5;
    params.keepout_radius_cells = seed % 3 == 0 ? 2.0 : 3.7;
    params.keepout_strength = seed % 4 == 0 ? 2.0 : 10.0;
    params.ks = seed % 5 == 0 ? 0.0 : 5.0;
    REQUIRE(planner->set_params(params) == ParamCheck::ok);
    const auto map = test::generated_map(seed, kSize);
    posix::load_obstacles(*planner, map);
    const posix::GridMap grown = with_cspace_blocked(map, params.robot_radius_cells);
    for (int q = 0; q < 3; ++q) {
      const Cell start = test::random_free_cell(map, rng);
      const Cell goal = test::random_free_cell(map, rng);
      if (start.x < 0 || goal.x < 0) continue;
      const bool path_exists = reachable(grown, start, goal);
      for (int mode = 0; mode < 3; ++mode) {
        SweepBudget budget;
        budget.sweeps = mode == 0 ? 1 : 2;
        budget.until_converged = mode == 2;
        const PlanStatus status = planner->plan(start, goal, budget);
        INFO("seed " << seed << " mode " << mode << " status " << to_string(status));
        REQUIRE_FALSE(planner->ascent_failed());
        if (status == PlanStatus::start_blocked || status == PlanStatus::goal_blocked) {
          REQUIRE_FALSE(path_exists);
          break;
        }
        REQUIRE((status == PlanStatus::ok) == path_exists);
        if (!path_exists) continue;
        REQUIRE(planner->count_cells_without_ascent() == 0);
        REQUIRE(test::path_problem(*planner, map, start, goal).empty());
      }
      (path_exists ? with_path : without_path) += 1;
    }
  }
  CHECK(with_path > 60);
  CHECK(without_path > 0);
}

// Start and goal beside a long wall: without the zone (ks = 0) the
// shortest path runs along the wall; with it the path leaves the wall and
// keeps the keep-out distance for all but the ends.
TEMPLATE_TEST_CASE("Keep-out zone: a path keeps off a wall where there is room", "[core][planner][keepout]",
                   FastPlanner, CompactPlanner, CompactFpuPlanner) {
  auto planner = std::make_unique<TestType>();
  const Cell start{4, 1}, goal{40, 1};
  const auto cells_near_wall = [&](double strength) {
    int near = 0;
    converged_path_with_zone(
        *planner, 44, 20, 3.0, strength,
        [](TestType& p) {
          for (int x = 0; x < 44; ++x) p.set_obstacle(Cell{x, 0}, true);
        },
        start, goal, [&near](Cell c) { near += c.y < 3 ? 1 : 0; });
    return near;
  };
  CHECK(cells_near_wall(0.0) == 37);  // the straight run at y = 1
  CHECK(cells_near_wall(10.0) <= 6);  // out and back in at the ends only
}

// A wall across the map with a one-cell-wide slot (every cell of it in
// the zone) straight between start and goal, and a wide gap further
// along: a weak zone takes the slot, a strong one the way round.
TEMPLATE_TEST_CASE("Keep-out zone: a narrow passage is taken when the way round costs more than the zone",
                   "[core][planner][keepout]", FastPlanner, CompactPlanner, CompactFpuPlanner) {
  auto planner = std::make_unique<TestType>();
  const Cell start{10, 8}, goal{10, 30};
  const auto through_slot = [&](double strength) {
    bool slot = false;
    converged_path_with_zone(
        *planner, 44, 40, 2.0, strength,
        [](TestType& p) {
          for (int x = 0; x < 44; ++x) {
            const bool in_slot = x == 10;
            const bool in_gap = x >= 30 && x <= 39;
            if (!in_slot && !in_gap) p.set_obstacle(Cell{x, 19}, true);
          }
        },
        start, goal,
        [&slot](Cell c) {
          slot = slot || c == Cell{10, 19};
        });
    return slot;
  };
  CHECK(through_slot(0.0));
  CHECK(through_slot(1.0));
  CHECK_FALSE(through_slot(30.0));
}
