#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include "core/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/oracle.h"

using namespace safepath;

TEST_CASE("CDT order lists exactly the reachable cells by non-decreasing 4-connected BFS distance", "[core][cdt]") {
  auto planner = std::make_unique<Planner<48, 48>>();
  for (std::uint32_t seed = 1; seed <= 80; ++seed) {
    const auto map = seed % 2 ? posix::random_blocks_map(48, 48, 0.3, seed) : posix::maze_map(48, 48, 1 + seed % 3, seed);
    const Cell goal = posix::nearest_free(map, static_cast<int>(seed % 48), static_cast<int>(seed * 5 % 48));
    posix::load_obstacles(*planner, map);
    planner->update_map();
    planner->update_order(goal);
    const auto dist = test::bfs4(map, goal.x, goal.y);
    std::size_t reachable = 0;
    for (int y = 0; y < 48; ++y) {
      for (int x = 0; x < 48; ++x) {
        const int d = dist[static_cast<std::size_t>(y) * 48 + x];
        INFO("seed " << seed << " cell " << x << "," << y);
        REQUIRE(planner->reachable(Cell{x, y}) == (d >= 0));
        if (d >= 0) ++reachable;
      }
    }
    REQUIRE(planner->reachable_count() == reachable);
    // The sweep order: the goal first, every reachable cell once, classes
    // in non-decreasing order (the interleaving permutes only within one).
    std::vector<char> listed(48 * 48, 0);
    int previous_class = 0;
    for (std::size_t q = 0; q < planner->reachable_count(); ++q) {
      const Cell c = planner->sweep_order_cell(q);
      INFO("seed " << seed << " position " << q);
      if (q == 0) REQUIRE(c == goal);
      const std::size_t i = static_cast<std::size_t>(c.y) * 48 + static_cast<std::size_t>(c.x);
      REQUIRE(dist[i] >= previous_class);
      REQUIRE(listed[i] == 0);
      listed[i] = 1;
      previous_class = dist[i];
    }
  }
}
