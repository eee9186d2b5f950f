// Textbook A* (binary heap, octile heuristic, 8-connected without corner
// cutting): the baseline the HNN planner is benchmarked against. Host only.
#pragma once

#include <vector>

#include "core/plan/grid.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

struct AStarResult {
  bool found = false;
  double length = 0.0;       // octile, in cells
  std::vector<Cell> path;    // start to goal
  std::size_t expanded = 0;  // nodes taken from the open list
};

class AStar {
 public:
  AStarResult search(const GridMap& map, Cell start, Cell goal);

 private:
  // Buffers kept between searches so repeated runs measure search, not allocation.
  std::vector<double> g_;
  std::vector<int> parent_;
  std::vector<unsigned char> closed_;
};

// True when the move from `from` in `direction` is legal on the map.
bool map_move_legal(const GridMap& map, Cell from, int direction);

}  // namespace safepath::posix
