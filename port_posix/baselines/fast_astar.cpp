#include "port_posix/baselines/fast_astar.h"

#include <algorithm>
#include <cstdlib>

namespace safepath::posix {
namespace {

constexpr std::uint32_t kUnreached = 0xFFFFFFFFu;

// Octile distance in open-space step costs: 2 x kUnitCost straight, its
// rounded sqrt(2) multiple diagonally; never more than any path's cost.
std::uint32_t heuristic(Cell a, Cell b) {
  const std::uint32_t dx = static_cast<std::uint32_t>(std::abs(a.x - b.x));
  const std::uint32_t dy = static_cast<std::uint32_t>(std::abs(a.y - b.y));
  const std::uint32_t straight = GridGraph::step_cost(GridGraph::kUnitCost, GridGraph::kUnitCost, false);
  const std::uint32_t diagonal = GridGraph::step_cost(GridGraph::kUnitCost, GridGraph::kUnitCost, true);
  const std::uint32_t lo = std::min(dx, dy), hi = std::max(dx, dy);
  return lo * diagonal + (hi - lo) * straight;
}

}  // namespace

FastAStarResult FastAStar::search(const GridGraph& g, Cell start, Cell goal) {
  FastAStarResult result;
  const std::size_t n = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
  g_.assign(n, kUnreached);
  parent_.assign(n, kUnreached);
  if (!g.free(start) || !g.free(goal)) return result;
  // f = g + h rises by at most a step plus the heuristic's change (no more
  // than a step) per move: the ring needs twice the dearest step.
  queue_.reset(2 * g.max_step, heuristic(start, goal));
  const std::uint32_t start_index = g.index(start), goal_index = g.index(goal);
  g_[start_index] = 0;
  queue_.push(heuristic(start, goal), start_index);
  while (!queue_.empty()) {
    std::uint32_t key = 0;
    const std::uint32_t index = queue_.pop(key);
    const Cell here = g.cell(index);
    if (key != g_[index] + heuristic(here, goal)) continue;  // stale
    ++result.settled;
    if (index == goal_index) break;
    const std::uint8_t legal = g.legal[index];
    const std::uint32_t here_cost = g.cost[index];
    for (int k = 0; k < 8; ++k) {
      if (!(legal & (1u << k))) continue;
      const auto next = g.neighbour(index, k);
      const std::uint32_t cost = g_[index] + GridGraph::step_cost(here_cost, g.cost[next], k >= 4);
      if (cost < g_[next]) {
        g_[next] = cost;
        parent_[next] = index;
        queue_.push(cost + heuristic(Cell{here.x + kDirectionDx[k], here.y + kDirectionDy[k]}, goal), next);
      }
    }
  }
  if (g_[goal_index] == kUnreached) return result;
  result.found = true;
  result.cost = g_[goal_index];
  for (std::uint32_t i = goal_index; i != kUnreached; i = parent_[i]) result.path.push_back(g.cell(i));
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

}  // namespace safepath::posix
