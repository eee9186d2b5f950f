// A navigation function by Dijkstra's algorithm from the goal, the way ROS's
// navfn computes one (the classic ROS global planner: the whole costmap's
// potential from the goal, then the path down its gradient), here over the
// same 8-connected grid and step costs as the other baselines (GridGraph)
// with Dial's exact buckets (one per integer key) instead of navfn's
// threshold buckets (one per cost band, settled in any order within it).
// Full propagation fills every reachable cell, what a navigation function
// is for (any start); stop-at-start ends when the start is settled. Host only.
#pragma once

#include <cstdint>
#include <vector>

#include "port_posix/baselines/bucket_queue.h"
#include "port_posix/baselines/grid_graph.h"

namespace safepath::posix {

struct NavFnResult {
  bool found = false;
  std::uint32_t cost = 0;   // the start's potential (GridGraph units)
  std::vector<Cell> path;   // start to goal, down the potential
  std::size_t settled = 0;  // cells taken from the queue
};

class NavFnDijkstra {
 public:
  static constexpr std::uint32_t kUnreached = 0xFFFFFFFFu;

  // The potential from `goal`; with stop_at_start, only until `start` is settled.
  NavFnResult plan(const GridGraph& graph, Cell start, Cell goal, bool stop_at_start);
  // The last plan's potential of a cell (kUnreached: not reached).
  std::uint32_t potential(const GridGraph& graph, Cell c) const { return potential_[graph.index(c)]; }

 private:
  // Kept between plans so repeated runs measure the search, not allocation.
  std::vector<std::uint32_t> potential_;
  BucketQueue queue_;
};

}  // namespace safepath::posix
