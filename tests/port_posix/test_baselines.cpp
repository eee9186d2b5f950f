// The bench's baselines: the bucket queue pops in key order, the navigation
// function and the fast A* find the same optimal costs (and ks = 0 lengths
// equal an octile Dijkstra's), along legal moves, and report no path when
// there is none.
#include <algorithm>
#include <queue>
#include <random>

#include "port_posix/baselines/astar.h"
#include "port_posix/baselines/bucket_queue.h"
#include "port_posix/baselines/fast_astar.h"
#include "port_posix/baselines/navfn_dijkstra.h"
#include "port_posix/maps/map_generators.h"
#include "tests/support/catch.h"
#include "tests/support/oracle.h"

using namespace safepath;
using namespace safepath::posix;

TEST_CASE("the bucket queue pops keys in order, like a binary heap", "[baselines]") {
  std::mt19937 rng(7);
  for (const std::uint32_t max_step : {1u, 7u, 724u, 5000u}) {
    BucketQueue buckets;
    buckets.reset(max_step);
    std::priority_queue<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<std::uint32_t, std::uint32_t>>,
                        std::greater<>>
        reference;
    std::uint32_t last = 0;
    std::uint32_t next_cell = 0;
    for (int op = 0; op < 5000; ++op) {
      if (reference.empty() || rng() % 3 != 0) {
        // Keys within max_step of the last one taken, as Dijkstra pushes them.
        const auto key = static_cast<std::uint32_t>(last + rng() % (max_step + 1));
        buckets.push(key, next_cell);
        reference.push({key, next_cell++});
      } else {
        std::uint32_t key = 0;
        (void)buckets.pop(key);
        REQUIRE(key == reference.top().first);
        reference.pop();
        last = key;
      }
      REQUIRE(buckets.empty() == reference.empty());
    }
  }
}

namespace {

bool legal_path(const GridGraph& g, const std::vector<Cell>& path, Cell start, Cell goal) {
  if (path.empty() || path.front().x != start.x || path.front().y != start.y || path.back().x != goal.x ||
      path.back().y != goal.y)
    return false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    bool legal = false;
    for (int k = 0; k < 8; ++k) {
      if (path[i - 1].x + kDirectionDx[k] == path[i].x && path[i - 1].y + kDirectionDy[k] == path[i].y)
        legal = (g.legal[g.index(path[i - 1])] >> k) & 1u;
    }
    if (!legal) return false;
  }
  return true;
}

// The path's cost in GridGraph units, step by step.
std::uint32_t path_cost(const GridGraph& g, const std::vector<Cell>& path) {
  std::uint32_t cost = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const bool diagonal = path[i].x != path[i - 1].x && path[i].y != path[i - 1].y;
    cost += GridGraph::step_cost(g.cost[g.index(path[i - 1])], g.cost[g.index(path[i])], diagonal);
  }
  return cost;
}

}  // namespace

TEST_CASE("the navigation function and the fast A* agree on optimal costs, with and without the safety term",
          "[baselines]") {
  NavFnDijkstra navfn;
  FastAStar astar;
  AStar textbook;
  std::mt19937 rng(11);
  int compared = 0;
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    const GridMap map = seed % 2 ? random_blocks_map(60, 45, 0.25, seed) : rooms_map(60, 45, 12, 3, seed);
    for (const double ks : {0.0, 5.0}) {
      const GridGraph g = build_grid_graph(map, ks, 5);
      for (int q = 0; q < 6; ++q) {
        const Cell start = nearest_free(map, static_cast<int>(rng() % 60), static_cast<int>(rng() % 45));
        const Cell goal = nearest_free(map, static_cast<int>(rng() % 60), static_cast<int>(rng() % 45));
        const NavFnResult full = navfn.plan(g, start, goal, false);
        const NavFnResult early = navfn.plan(g, start, goal, true);
        const FastAStarResult a = astar.search(g, start, goal);
        const double reference = test::dijkstra_octile(map, start.x, start.y, goal.x, goal.y);
        INFO("seed " << seed << " ks " << ks << " query " << q);
        REQUIRE(full.found == std::isfinite(reference));
        REQUIRE(early.found == full.found);
        REQUIRE(a.found == full.found);
        if (!full.found) continue;
        ++compared;
        CHECK(full.cost == a.cost);
        CHECK(early.cost == a.cost);
        CHECK(early.settled <= full.settled);
        CHECK(a.settled <= full.settled);
        CHECK(legal_path(g, full.path, start, goal));
        CHECK(legal_path(g, a.path, start, goal));
        CHECK(path_cost(g, full.path) == full.cost);
        CHECK(path_cost(g, a.path) == a.cost);
        if (ks == 0.0) {
          // Integer diagonals (724/512) against exact octile: equal to 0.02%.
          CHECK(octile_path_length(full.path) == Approx(reference).epsilon(2e-4));
          CHECK(octile_path_length(a.path) == Approx(textbook.search(map, start, goal).length).epsilon(2e-4));
        }
      }
    }
  }
  CHECK(compared > 100);
}

TEST_CASE("the baselines report no path between separated cells", "[baselines]") {
  GridMap map = random_blocks_map(30, 20, 0.0, 1);
  for (int y = 0; y < 20; ++y) map.blocked[static_cast<std::size_t>(y) * 30 + 15] = 1;
  const GridGraph g = build_grid_graph(map, 5.0, 5);
  NavFnDijkstra navfn;
  FastAStar astar;
  CHECK_FALSE(navfn.plan(g, Cell{2, 2}, Cell{27, 17}, false).found);
  CHECK_FALSE(navfn.plan(g, Cell{2, 2}, Cell{27, 17}, true).found);
  CHECK_FALSE(astar.search(g, Cell{2, 2}, Cell{27, 17}).found);
  CHECK_FALSE(astar.search(g, Cell{2, 2}, Cell{15, 5}).found);  // the goal is a wall
}
