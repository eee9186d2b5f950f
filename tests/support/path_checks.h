// Checks on a planner's path against the true map, shared by the tests.
#pragma once

#include <cstdlib>
#include <string>

#include "core/plan/grid.h"
#include "tests/support/oracle.h"

namespace safepath::test {

// Empty string when every step is a legal 8-connected move (no corner
// cutting) from start to goal; else what is wrong.
template <typename P>
std::string path_problem(const P& planner, const GridMap& map, Cell start, Cell goal) {
  const auto& path = planner.path();
  if (path.empty()) return "empty path";
  if (planner.path_cell(0) != start) return "path does not begin at the start";
  if (planner.path_cell(path.size() - 1) != goal) return "path does not end at the goal";
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Cell a = planner.path_cell(i - 1);
    const Cell b = planner.path_cell(i);
    int direction = -1;
    for (int k = 0; k < 8; ++k) {
      if (a.x + kDx[k] == b.x && a.y + kDy[k] == b.y) direction = k;
    }
    if (direction < 0) return "step " + std::to_string(i) + " is not to a neighbour";
    if (!legal_move(map, a.x, a.y, direction)) return "step " + std::to_string(i) + " is illegal";
  }
  return {};
}

}  // namespace safepath::test
