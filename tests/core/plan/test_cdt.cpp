#include <memory>
#include <vector>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"
#include "tests/support/oracle.h"

using namespace safepath;

namespace {

// Seeds 1-80 are random blocks and mazes; seed 0 is the open map, whose
// queue fills the whole grid (the host search's one slot of slack).
template <typename P>
void check_cdt_order(P& planner_object) {
  P* const planner = &planner_object;
  for (std::uint32_t seed = 0; seed <= 80; ++seed) {
    const auto map = seed == 0       ? posix::GridMap{48, 48, std::vector<std::uint8_t>(48 * 48, 0)}
                     : seed % 2 != 0 ? posix::random_blocks_map(48, 48, 0.3, seed)
                                     : posix::maze_map(48, 48, 1 + seed % 3, seed);
    const Cell goal = posix::nearest_free(map, static_cast<int>(seed % 48), static_cast<int>(seed * 5 % 48));
    posix::load_obstacles(*planner, map);
    planner->commit_map_edits();
    (void)planner->route_status(goal, goal);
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

}  // namespace

// The fast layout's search is the host's (interleaved classes, branch-free
// visits); the compact layouts' is the microcontrollers'.
TEST_CASE("CDT order lists exactly the reachable cells by non-decreasing 4-connected BFS distance", "[core][cdt]") {
  SECTION("host search (fast layout)") { check_cdt_order(*std::make_unique<Planner<48, 48>>()); }
  SECTION("microcontroller search (compact layout)") {
    check_cdt_order(*std::make_unique<Planner<48, 48, 48 * 48, 15, PlannerMemory::compact>>());
  }
}

TEST_CASE("A bounded CDT holds exactly the cells up to the start's class plus the bound, in the full order",
          "[core][cdt]") {
  auto whole = std::make_unique<Planner<48, 48>>();
  auto bounded = std::make_unique<Planner<48, 48>>();
  std::size_t stopped = 0;
  for (std::uint32_t seed = 1; seed <= 80; ++seed) {
    const auto map =
        seed % 2 ? posix::random_blocks_map(48, 48, 0.3, seed) : posix::maze_map(48, 48, 1 + seed % 3, seed);
    const Cell goal = posix::nearest_free(map, static_cast<int>(seed % 48), static_cast<int>(seed * 5 % 48));
    const Cell start =
        seed % 7 == 0 ? goal
                      : posix::nearest_free(map, static_cast<int>(seed * 11 % 48), static_cast<int>(seed * 3 % 48));
    const std::uint32_t beyond = seed % 5;
    posix::load_obstacles(*whole, map);
    posix::load_obstacles(*bounded, map);
    whole->commit_map_edits();
    bounded->commit_map_edits();
    (void)whole->route_status(goal, goal);
    (void)bounded->route_status(start, goal, beyond);
    const auto dist = test::bfs4(map, goal.x, goal.y);
    const int start_class = dist[static_cast<std::size_t>(start.y) * 48 + static_cast<std::size_t>(start.x)];
    INFO("seed " << seed << " start class " << start_class << " beyond " << beyond);
    std::size_t expected = 0;
    for (int y = 0; y < 48; ++y) {
      for (int x = 0; x < 48; ++x) {
        const int d = dist[static_cast<std::size_t>(y) * 48 + x];
        // Unreachable start: the search runs to the end.
        const bool held = d >= 0 && (start_class < 0 || d <= start_class + static_cast<int>(beyond));
        INFO("cell " << x << "," << y << " class " << d);
        REQUIRE(bounded->reachable(Cell{x, y}) == held);
        expected += held ? 1 : 0;
      }
    }
    REQUIRE(bounded->reachable_count() == expected);
    // Same prefix of the same order: the sweeps visit the held cells as the
    // full CDTGSIM does.
    for (std::size_t q = 0; q < bounded->reachable_count(); ++q)
      REQUIRE(bounded->sweep_order_cell(q) == whole->sweep_order_cell(q));
    stopped += bounded->reachable_count() < whole->reachable_count() ? 1 : 0;
  }
  CHECK(stopped > 40);
}
