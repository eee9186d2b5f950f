// A* with a fast queue: integer step costs (GridGraph) and Dial's buckets
// (bucket_queue.h), which need keys that never decrease: f = g + h does
// not, because the octile heuristic (open space's step costs, the cheapest
// there are) is consistent. The same
// optimal costs as NavFnDijkstra from the other end, settling far fewer
// cells. Host only.
#pragma once

#include <cstdint>
#include <vector>

#include "port_posix/baselines/bucket_queue.h"
#include "port_posix/baselines/grid_graph.h"

namespace safepath::posix {

struct FastAStarResult {
  bool found = false;
  std::uint32_t cost = 0;   // GridGraph units
  std::vector<Cell> path;   // start to goal
  std::size_t settled = 0;  // cells taken from the queue
};

class FastAStar {
 public:
  FastAStarResult search(const GridGraph& graph, Cell start, Cell goal);

 private:
  std::vector<std::uint32_t> g_;
  std::vector<std::uint32_t> parent_;
  BucketQueue queue_;
};

}  // namespace safepath::posix
