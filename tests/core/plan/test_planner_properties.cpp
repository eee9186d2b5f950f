// Property tests on hundreds of generated maps against independent oracles.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"
#include "tests/support/oracle.h"
#include "tests/support/path_checks.h"

using namespace safepath;

namespace {

constexpr int kSize = 56;
using TestPlanner = Planner<kSize, kSize>;
using CompactPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact>;
using CompactFpuPlanner = Planner<kSize, kSize, kSize * kSize, 15, PlannerMemory::compact_fpu>;

posix::GridMap generated_map(std::uint32_t seed) {
  const int w = 24 + static_cast<int>(seed * 13 % (kSize - 23));
  const int h = 24 + static_cast<int>(seed * 7 % (kSize - 23));
  switch (seed % 4) {
    case 0:
      return posix::random_blocks_map(w, h, 0.10 + 0.05 * (seed % 5), seed);
    case 1:
      return posix::maze_map(w, h, 1 + static_cast<int>(seed % 3), seed);
    case 2:
      return posix::rooms_map(w, h, 5 + static_cast<int>(seed % 6), 1 + static_cast<int>(seed % 3), seed);
    default:
      return posix::random_rectangles_map(w, h, 10 + static_cast<int>(seed % 20), 8, seed);
  }
}

std::vector<std::pair<Cell, Cell>> queries(const posix::GridMap& map, std::uint32_t seed) {
  std::vector<std::pair<Cell, Cell>> q;
  for (std::uint32_t k = 0; k < 3; ++k) {
    const std::uint32_t r = seed * 2654435761u + k * 40503u;
    const Cell s =
        posix::nearest_free(map, static_cast<int>(r % 97 % map.width), static_cast<int>(r / 97 % map.height));
    const Cell g = posix::nearest_free(map, static_cast<int>(r / 13 % map.width), static_cast<int>(r / 7 % map.height));
    if (s.x >= 0 && g.x >= 0) q.push_back({s, g});
  }
  return q;
}

double mean_clearance(const TestPlanner& planner) {
  double sum = 0;
  for (std::size_t i = 0; i < planner.path().size(); ++i) sum += planner.clearance(planner.path_cell(i));
  return sum / static_cast<double>(planner.path().size());
}

double share_touching(const TestPlanner& planner) {
  std::size_t touching = 0;
  for (std::size_t i = 0; i < planner.path().size(); ++i)
    touching += planner.clearance(planner.path_cell(i)) < 1.5 ? 1 : 0;
  return static_cast<double>(touching) / static_cast<double>(planner.path().size());
}

}  // namespace

TEMPLATE_TEST_CASE("Path exists iff reachable, every step legal, no local maxima after 1, 2 sweeps and convergence",
                   "[core][planner][property]", TestPlanner, CompactPlanner, CompactFpuPlanner) {
  auto planner = std::make_unique<TestType>();
  int with_path = 0;
  int without_path = 0;
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    const auto map = generated_map(seed);
    posix::load_obstacles(*planner, map);
    for (const auto& [start, goal] : queries(map, seed)) {
      const bool reachable = std::isfinite(test::dijkstra_octile(map, start.x, start.y, goal.x, goal.y));
      for (int mode = 0; mode < 3; ++mode) {
        SweepBudget budget;
        budget.sweeps = mode == 0 ? 1 : 2;
        budget.until_converged = mode == 2;
        const PlanStatus status = planner->plan(start, goal, budget);
        INFO("seed " << seed << " start " << start.x << "," << start.y << " goal " << goal.x << "," << goal.y
                     << " mode " << mode);
        REQUIRE((status == PlanStatus::ok) == reachable);
        REQUIRE_FALSE(planner->ascent_failed());
        if (reachable) {
          // Sweeps ran: every reached cell has a strictly ascending neighbour.
          REQUIRE(planner->count_cells_without_ascent() == 0);
          REQUIRE(test::path_problem(*planner, map, start, goal).empty());
        } else {
          REQUIRE(status == PlanStatus::no_path);
        }
      }
      (reachable ? with_path : without_path) += 1;
    }
  }
  // The generators must exercise both outcomes.
  CHECK(with_path > 300);
  CHECK(without_path > 10);
}

TEST_CASE("With ks = 0 and convergence, paths are octile-optimal within 0.5% (median)", "[core][planner][property]") {
  auto planner = std::make_unique<TestPlanner>();
  HnnParams params;
  params.ks = 0.0;
  REQUIRE(planner->set_params(params) == ParamCheck::ok);
  std::vector<double> ratios;
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    const auto map = generated_map(seed);
    posix::load_obstacles(*planner, map);
    for (const auto& [start, goal] : queries(map, seed)) {
      const double optimal = test::dijkstra_octile(map, start.x, start.y, goal.x, goal.y);
      if (!std::isfinite(optimal) || optimal < 1.0) continue;
      SweepBudget budget;
      budget.until_converged = true;
      REQUIRE(planner->plan(start, goal, budget) == PlanStatus::ok);
      ratios.push_back(planner->path_length() / optimal);
    }
  }
  REQUIRE(ratios.size() > 300);
  std::sort(ratios.begin(), ratios.end());
  const double median = ratios[ratios.size() / 2];
  INFO("median " << median << " worst " << ratios.back());
  CHECK(ratios.front() >= 1.0 - 1e-9);  // nothing beats the optimum
  CHECK(median <= 1.005);
  CHECK(ratios.back() <= 1.06);
}

// Compact planners keep the BFS order within a class (cdt.h), the fast one
// interleaves it: both are CDTGSIM orders, but after 2 sweeps their fields
// differ, so the potentials are compared converged, and the two compact
// potentials (same order) after the paper's 2 sweeps.
template <typename Reference, typename Compact>
void compare_paths(bool converged) {
  auto reference = std::make_unique<Reference>();
  auto compact = std::make_unique<Compact>();
  SweepBudget budget;
  budget.until_converged = converged;
  std::vector<double> ratios;
  std::size_t identical = 0;
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    const auto map = generated_map(seed);
    posix::load_obstacles(*reference, map);
    posix::load_obstacles(*compact, map);
    for (const auto& [start, goal] : queries(map, seed)) {
      const PlanStatus status = reference->plan(start, goal, budget);
      INFO("seed " << seed);
      REQUIRE(compact->plan(start, goal, budget) == status);
      if (status != PlanStatus::ok || reference->path_length() < 1.0) continue;
      ratios.push_back(compact->path_length() / reference->path_length());
      identical += compact->path().size() == reference->path().size() ? 1 : 0;
    }
  }
  REQUIRE(ratios.size() > 300);
  std::sort(ratios.begin(), ratios.end());
  INFO("median " << ratios[ratios.size() / 2] << " best " << ratios.front() << " worst " << ratios.back());
  CHECK(ratios[ratios.size() / 2] == Approx(1.0).margin(1e-9));
  CHECK(ratios.back() <= 1.03);
  CHECK(identical > ratios.size() * 9 / 10);
}

TEST_CASE("The compact planners' converged paths are as short as the fast planner's", "[core][planner][property]") {
  compare_paths<TestPlanner, CompactPlanner>(true);
  compare_paths<TestPlanner, CompactFpuPlanner>(true);
}

TEST_CASE("After 2 sweeps the paged-float and fixed-point planners' paths agree", "[core][planner][property]") {
  compare_paths<CompactPlanner, CompactFpuPlanner>(false);
}

TEST_CASE("With ks > 0 paths keep further from obstacles than with ks = 0", "[core][planner][property]") {
  auto planner = std::make_unique<TestPlanner>();
  double clearance_shortest = 0, clearance_safe = 0, touching_shortest = 0, touching_safe = 0;
  int count = 0;
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    if (seed % 4 == 1) continue;  // 1-wide maze corridors leave no room to keep away
    const auto map = generated_map(seed);
    posix::load_obstacles(*planner, map);
    for (const auto& [start, goal] : queries(map, seed)) {
      HnnParams params;
      params.ks = 0.0;
      planner->set_params(params);
      SweepBudget budget;
      budget.until_converged = true;
      if (planner->plan(start, goal, budget) != PlanStatus::ok || planner->path().size() < 10) continue;
      clearance_shortest += mean_clearance(*planner);
      touching_shortest += share_touching(*planner);
      params.ks = 5.0;
      planner->set_params(params);
      REQUIRE(planner->plan(start, goal, budget) == PlanStatus::ok);
      clearance_safe += mean_clearance(*planner);
      touching_safe += share_touching(*planner);
      ++count;
    }
  }
  REQUIRE(count > 100);
  INFO("mean clearance " << clearance_shortest / count << " -> " << clearance_safe / count << ", share touching "
                         << touching_shortest / count << " -> " << touching_safe / count);
  CHECK(clearance_safe > clearance_shortest * 1.05);
  CHECK(touching_safe < touching_shortest * 0.8);
}

TEST_CASE("Bad inputs are refused with the right status", "[core][planner]") {
  static Planner<12, 10, 8> planner;  // path buffer of 8 cells
  planner.clear_map();
  const SweepBudget budget;
  CHECK(planner.plan(Cell{-1, 0}, Cell{5, 5}, budget) == PlanStatus::out_of_bounds);
  CHECK(planner.plan(Cell{0, 0}, Cell{12, 5}, budget) == PlanStatus::out_of_bounds);
  CHECK(planner.plan(Cell{0, 0}, Cell{5, 10}, budget) == PlanStatus::out_of_bounds);
  planner.set_obstacle(Cell{0, 0}, true);
  CHECK(planner.plan(Cell{0, 0}, Cell{5, 5}, budget) == PlanStatus::start_blocked);
  CHECK(planner.plan(Cell{1, 1}, Cell{0, 0}, budget) == PlanStatus::goal_blocked);
  // A wall splits the map: no path.
  for (int y = 0; y < 10; ++y) planner.set_obstacle(Cell{6, y}, true);
  CHECK(planner.plan(Cell{1, 1}, Cell{9, 5}, budget) == PlanStatus::no_path);
  CHECK(planner.path().empty());
  // Path longer than the 8-cell buffer.
  planner.clear_map();
  CHECK(planner.plan(Cell{0, 0}, Cell{11, 0}, budget) == PlanStatus::path_too_long);
  CHECK(planner.plan(Cell{0, 0}, Cell{7, 0}, budget) == PlanStatus::ok);
  CHECK(planner.path().size() == 8);
  CHECK_FALSE(planner.set_obstacle(Cell{12, 0}, true));
  // Start equals goal: a one-cell path.
  CHECK(planner.plan(Cell{3, 3}, Cell{3, 3}, budget) == PlanStatus::ok);
  CHECK(planner.path().size() == 1);
  CHECK(planner.path_length() == 0.0);
}

TEMPLATE_TEST_CASE("Bounded sweeps: no local maxima, path iff reachable, and the full sweeps' values up to the bound",
                   "[core][planner][property]", TestPlanner, CompactPlanner, CompactFpuPlanner) {
  auto full = std::make_unique<TestType>();
  auto bounded = std::make_unique<TestType>();
  std::size_t compared = 0, narrower = 0, same_paths = 0, class_monotone = 0;
  for (std::uint32_t seed = 1; seed <= 160; ++seed) {
    const auto map = generated_map(seed);
    posix::load_obstacles(*full, map);
    posix::load_obstacles(*bounded, map);
    for (const auto& [start, goal] : queries(map, seed)) {
      const std::vector<int> cls = test::bfs4(map, goal.x, goal.y);
      const std::uint32_t sweeps = 1 + seed % 2;
      const std::uint32_t beyond = std::vector<std::uint32_t>{0, 2, 4, 9}[seed % 4];
      SweepBudget whole;
      whole.sweeps = sweeps;
      SweepBudget part = whole;
      part.classes_beyond_start = beyond;
      full->force_full_replan();
      bounded->force_full_replan();
      const PlanStatus status = full->plan(start, goal, whole);
      INFO("seed " << seed << " sweeps " << sweeps << " beyond " << beyond);
      REQUIRE(bounded->plan(start, goal, part) == status);
      if (status != PlanStatus::ok) continue;
      ++compared;
      REQUIRE(bounded->count_cells_without_ascent() == 0);
      REQUIRE_FALSE(bounded->ascent_failed());
      REQUIRE(test::path_problem(*bounded, map, start, goal).empty());
      const int start_class = cls[static_cast<std::size_t>(start.y * map.width + start.x)];
      narrower += bounded->reachable_count() < full->reachable_count() ? 1 : 0;
      // Every cell the bounded search holds is within the bound, and the
      // cells deep enough inside it carry exactly the full sweeps' values.
      const int exact_up_to = start_class + static_cast<int>(beyond) - 2 * (static_cast<int>(sweeps) - 1);
      for (int y = 0; y < map.height; ++y) {
        for (int x = 0; x < map.width; ++x) {
          const int c = cls[static_cast<std::size_t>(y * map.width + x)];
          if (bounded->reachable(Cell{x, y})) REQUIRE(c <= start_class + static_cast<int>(beyond));
          if (c < 0 || c > exact_up_to) continue;
          const ExtFloat a = full->potential(Cell{x, y});
          const ExtFloat b = bounded->potential(Cell{x, y});
          INFO("cell " << x << "," << y << " class " << c);
          REQUIRE(a.mantissa == b.mantissa);
          REQUIRE(a.exponent == b.exponent);
        }
      }
      // With K >= 2s a path that never leaves the start's class range is the full one.
      bool monotone = true;
      for (std::size_t i = 0; i < full->path().size(); ++i) {
        const Cell p = full->path_cell(i);
        monotone = monotone && cls[static_cast<std::size_t>(p.y * map.width + p.x)] <= start_class;
      }
      if (monotone && beyond >= 2 * sweeps) {
        ++class_monotone;
        REQUIRE(bounded->path().size() == full->path().size());
        bool same = true;
        for (std::size_t i = 0; i < full->path().size(); ++i) same = same && full->path()[i] == bounded->path()[i];
        REQUIRE(same);
        ++same_paths;
      }
    }
  }
  INFO("compared " << compared << " narrower " << narrower << " class-monotone " << class_monotone);
  CHECK(compared > 250);
  CHECK(narrower > compared / 2);
  CHECK(same_paths > 40);
}

TEMPLATE_TEST_CASE("Bounded sweeps follow a moving start and keep the field when only the bound changes",
                   "[core][planner]", TestPlanner, CompactPlanner, CompactFpuPlanner) {
  auto planner = std::make_unique<TestType>();
  const auto map = posix::random_blocks_map(50, 40, 0.15, 7);
  posix::load_obstacles(*planner, map);
  const Cell goal = posix::nearest_free(map, 45, 35);
  SweepBudget budget;
  budget.classes_beyond_start = 4;
  // Walk the start along the planned path, then jump it back to the far
  // corner (beyond the bounded search): every decision must find the goal.
  Cell start = posix::nearest_free(map, 2, 2);
  REQUIRE(planner->plan(start, goal, budget) == PlanStatus::ok);
  const std::size_t first_count = planner->reachable_count();
  for (int step = 0; step < 20; ++step) {
    REQUIRE(planner->path().size() > 1);
    start = planner->path_cell(1);
    REQUIRE(planner->plan(start, goal, budget) == PlanStatus::ok);
    REQUIRE(planner->count_cells_without_ascent() == 0);
  }
  const std::uint32_t sweeps_before = planner->field_sweeps();
  const Cell far = posix::nearest_free(map, 1, 38);
  REQUIRE(planner->plan(far, goal, budget) == PlanStatus::ok);
  CHECK(planner->field_sweeps() == sweeps_before + 2);  // same map: the field was kept
  REQUIRE(planner->count_cells_without_ascent() == 0);
  REQUIRE(test::path_problem(*planner, map, far, goal).empty());
  CHECK(planner->reachable_count() > first_count / 2);  // searched again, to the far start's bound
}
