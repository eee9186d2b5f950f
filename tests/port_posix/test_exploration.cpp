// On-line planning in unknown worlds: the HNN never meets a local maximum in
// any decision, reaches every reachable goal, reports unreachable ones, and
// never collides; D* Lite, the baseline, agrees with Dijkstra.
#include <cmath>
#include <random>

#include "port_posix/baselines/dstar_lite.h"
#include "port_posix/explore/exploration.h"
#include "port_posix/explore/explore_scene.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"
#include "tests/support/oracle.h"

using namespace safepath;
using namespace safepath::posix;

namespace {

constexpr int kSize = 40;

GridMap world_for(std::uint32_t seed) {
  switch (seed % 6) {
    case 0:
      return random_blocks_map(kSize, kSize, 0.12 + 0.04 * (seed % 4), seed);
    case 1:
      return maze_map(kSize, kSize, 2 + static_cast<int>(seed % 2), seed);
    case 2:
      return rooms_map(kSize, kSize, 8, 2, seed);
    case 3:
      return u_traps_map(kSize, kSize, 4 + static_cast<int>(seed % 4), seed);
    case 4:
      return spiral_map(kSize, kSize, 2 + static_cast<int>(seed % 2), seed);
    default:
      return random_rectangles_map(kSize, kSize, 14, 8, seed);
  }
}

}  // namespace

TEST_CASE("Exploration: no local maximum in any decision, goal reached iff reachable, no collisions",
          "[posix][explore][property]") {
  // Each world twice: the paper's sweeps, and bounded sweeps (the robot
  // moves, so the bounded search follows it).
  const bool bounded = GENERATE(false, true);
  SweepBudget budget;
  if (bounded) budget.classes_beyond_start = 4;
  HnnAgent<kSize, kSize> agent(HnnParams{}, budget);
  std::size_t decisions = 0;
  int reached = 0;
  int unreachable = 0;
  for (std::uint32_t seed = 1; seed <= 240; ++seed) {
    const GridMap world = world_for(seed);
    const std::vector<double> clearance = world_clearance(world);
    std::mt19937 rng(seed);
    for (int pair = 0; pair < 2; ++pair) {
      Cell start = posix::nearest_free_random(world, rng);
      Cell goal = posix::nearest_free_random(world, rng);
      if (seed % 6 == 4 && pair == 0) goal = nearest_free(world, kSize / 2, kSize / 2);  // the spiral's centre
      ExploreSettings settings;
      settings.sense = seed % 5 == 0 ? SenseMode::disc : SenseMode::line_of_sight;
      settings.legs = seed % 7 == 0 ? 3 : 1;
      std::size_t bad = 0;
      const ExploreReport report = explore(world, clearance, start, goal, agent, settings, [&](const DecisionView&) {
        ++decisions;
        bad += agent.explorer().planner().count_cells_without_ascent();
        if (agent.explorer().planner().ascent_failed()) ++bad;
      });
      const bool reachable = std::isfinite(test::dijkstra_octile(world, start.x, start.y, goal.x, goal.y));
      INFO("bounded " << bounded << " seed " << seed << " pair " << pair << " status " << report.status);
      REQUIRE(bad == 0);
      REQUIRE(report.collisions == 0);
      REQUIRE(report.illegal_moves == 0);
      REQUIRE((report.status == "reached") == reachable);
      if (!reachable) REQUIRE(report.status == "unreachable");
      // Every move in the trajectory is a legal step on the true world.
      for (std::size_t i = 1; i < report.trajectory.size(); ++i) {
        const int k = move_direction(report.trajectory[i - 1], report.trajectory[i]);
        REQUIRE(k >= 0);
        REQUIRE(map_move_legal(world, report.trajectory[i - 1], k));
      }
      (reachable ? reached : unreachable) += 1;
    }
  }
  CHECK(reached > 300);
  CHECK(unreachable > 10);
  CHECK(decisions > 20000);
}

TEST_CASE("Line-of-sight sensing: a wall hides what is behind it, disc sensing does not", "[posix][explore]") {
  GridMap world = random_blocks_map(21, 21, 0.0, 1);
  for (int y = 0; y < 21; ++y) world.blocked[static_cast<std::size_t>(y) * 21 + 12] = 1;  // wall at x = 12
  world.blocked[static_cast<std::size_t>(10) * 21 + 15] = 1;                              // hidden obstacle
  GridSensor los(world, 10.0, SenseMode::line_of_sight);
  GridSensor disc(world, 10.0, SenseMode::disc);
  const auto seen = [](const std::vector<CellObservation>& obs, Cell c) {
    for (const auto& o : obs)
      if (o.cell == c) return true;
    return false;
  };
  const Cell robot{5, 10};
  const auto& a = los.sense(robot);
  CHECK(seen(a, Cell{12, 10}));  // the wall itself
  CHECK_FALSE(seen(a, Cell{15, 10}));
  CHECK_FALSE(seen(a, Cell{14, 10}));
  CHECK(seen(a, Cell{5, 0}));         // radius 10 straight up
  CHECK_FALSE(seen(a, Cell{12, 2}));  // distance sqrt(49 + 64) > 10
  const auto& b = disc.sense(robot);
  CHECK(seen(b, Cell{15, 10}));
}

TEST_CASE("D* Lite: optimal lengths on known maps, and after every on-line change", "[posix][dstar]") {
  DStarLite dstar;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const GridMap world = world_for(seed);
    std::mt19937 rng(seed);
    const Cell start = posix::nearest_free_random(world, rng);
    const Cell goal = posix::nearest_free_random(world, rng);
    dstar.reset(kSize, kSize, start, goal);
    // Reveal the world in random batches, replanning after each.
    std::vector<int> cells;
    for (int i = 0; i < kSize * kSize; ++i)
      if (world.blocked[static_cast<std::size_t>(i)]) cells.push_back(i);
    std::shuffle(cells.begin(), cells.end(), rng);
    GridMap known = random_blocks_map(kSize, kSize, 0.0, 1);
    std::size_t revealed = 0;
    while (true) {
      const bool found = dstar.replan();
      const double expected = test::dijkstra_octile(known, start.x, start.y, goal.x, goal.y);
      INFO("seed " << seed << " revealed " << revealed);
      REQUIRE(found == std::isfinite(expected));
      // Integer step costs: sqrt(2) is rounded to a relative error of 2e-7.
      if (found) REQUIRE(dstar.start_cost() == Approx(expected).epsilon(1e-6));
      if (revealed == cells.size()) break;
      const std::size_t batch = std::min<std::size_t>(cells.size() - revealed, 1 + rng() % 25);
      for (std::size_t k = 0; k < batch; ++k, ++revealed) {
        const int i = cells[revealed];
        known.blocked[static_cast<std::size_t>(i)] = 1;
        dstar.set_obstacle(Cell{i % kSize, i / kSize}, true);
      }
    }
  }
}

TEST_CASE("D* Lite exploration reaches reachable goals without collisions", "[posix][dstar]") {
  DStarAgent agent;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const GridMap world = world_for(seed);
    const std::vector<double> clearance = world_clearance(world);
    const Cell start = nearest_free(world, 1, 1);
    const Cell goal = nearest_free(world, kSize - 2, kSize - 2);
    ExploreSettings settings;
    const ExploreReport report = explore(world, clearance, start, goal, agent, settings, [](const DecisionView&) {});
    const bool reachable = std::isfinite(test::dijkstra_octile(world, start.x, start.y, goal.x, goal.y));
    INFO("seed " << seed);
    REQUIRE((report.status == "reached") == reachable);
    REQUIRE(report.collisions == 0);
    REQUIRE(report.illegal_moves == 0);
  }
}
