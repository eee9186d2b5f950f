#include "port_posix/baselines/navfn_dijkstra.h"

namespace safepath::posix {

NavFnResult NavFnDijkstra::plan(const GridGraph& g, Cell start, Cell goal, bool stop_at_start) {
  NavFnResult result;
  potential_.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), kUnreached);
  if (!g.free(start) || !g.free(goal)) return result;
  queue_.reset(g.max_step);
  const std::uint32_t goal_index = g.index(goal);
  const std::uint32_t start_index = g.index(start);
  potential_[goal_index] = 0;
  queue_.push(0, goal_index);
  while (!queue_.empty()) {
    std::uint32_t here_key = 0;
    const std::uint32_t here = queue_.pop(here_key);
    if (here_key != potential_[here]) continue;  // a stale entry: settled with a smaller key
    ++result.settled;
    if (stop_at_start && here == start_index) break;
    const std::uint8_t legal = g.legal[here];
    const std::uint32_t here_cost = g.cost[here];
    for (int k = 0; k < 8; ++k) {
      if (!(legal & (1u << k))) continue;
      const auto next = g.neighbour(here, k);
      const std::uint32_t key = here_key + GridGraph::step_cost(here_cost, g.cost[next], k >= 4);
      if (key < potential_[next]) {
        potential_[next] = key;
        queue_.push(key, next);
      }
    }
  }
  if (potential_[start_index] == kUnreached) return result;
  result.found = true;
  result.cost = potential_[start_index];
  // Down the potential: each step to the neighbour through which the
  // start's potential was reached (the one minimising potential + step),
  // which lowers the potential strictly, so at most one step per cell.
  std::uint32_t here = start_index;
  result.path.push_back(start);
  for (std::size_t step = 0; here != goal_index && step < potential_.size(); ++step) {
    std::uint32_t best = here, best_key = kUnreached;
    for (int k = 0; k < 8; ++k) {
      if (!(g.legal[here] & (1u << k))) continue;
      const auto next = g.neighbour(here, k);
      if (potential_[next] == kUnreached) continue;
      const std::uint32_t key = potential_[next] + GridGraph::step_cost(g.cost[here], g.cost[next], k >= 4);
      if (key < best_key) {
        best_key = key;
        best = next;
      }
    }
    if (best == here) break;
    here = best;
    result.path.push_back(g.cell(here));
  }
  return result;
}

}  // namespace safepath::posix
