#include "port_posix/baselines/astar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace safepath::posix {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;

double octile(Cell a, Cell b) {
  const double dx = std::abs(a.x - b.x);
  const double dy = std::abs(a.y - b.y);
  return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
}

bool free_cell(const GridMap& map, int x, int y) {
  return x >= 0 && y >= 0 && x < map.width && y < map.height && !map.is_blocked(x, y);
}

}  // namespace

bool map_move_legal(const GridMap& map, Cell from, int direction) {
  const int dx = kDirectionDx[direction];
  const int dy = kDirectionDy[direction];
  if (!free_cell(map, from.x, from.y) || !free_cell(map, from.x + dx, from.y + dy)) return false;
  if (dx != 0 && dy != 0) return free_cell(map, from.x + dx, from.y) && free_cell(map, from.x, from.y + dy);
  return true;
}

AStarResult AStar::search(const GridMap& map, Cell start, Cell goal) {
  AStarResult result;
  if (!free_cell(map, start.x, start.y) || !free_cell(map, goal.x, goal.y)) return result;
  const std::size_t n = static_cast<std::size_t>(map.width) * map.height;
  g_.assign(n, std::numeric_limits<double>::infinity());
  parent_.assign(n, -1);
  closed_.assign(n, 0);
  const auto index = [&](Cell c) { return c.y * map.width + c.x; };
  struct Entry {
    double f;
    double g;
    int cell;
    bool operator<(const Entry& o) const { return f > o.f || (f == o.f && g < o.g); }  // min-heap, deeper first on ties
  };
  std::priority_queue<Entry> open;
  const int start_index = index(start);
  const int goal_index = index(goal);
  g_[start_index] = 0.0;
  open.push({octile(start, goal), 0.0, start_index});
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    if (closed_[top.cell]) continue;
    closed_[top.cell] = 1;
    ++result.expanded;
    if (top.cell == goal_index) break;
    const Cell c{top.cell % map.width, top.cell / map.width};
    for (int k = 0; k < kNeighbourCount; ++k) {
      if (!map_move_legal(map, c, k)) continue;
      const Cell nb{c.x + kDirectionDx[k], c.y + kDirectionDy[k]};
      const int j = index(nb);
      if (closed_[j]) continue;
      const double g = top.g + (k < kOrthogonalCount ? 1.0 : kSqrt2);
      if (g < g_[j]) {
        g_[j] = g;
        parent_[j] = top.cell;
        open.push({g + octile(nb, goal), g, j});
      }
    }
  }
  if (!closed_[goal_index]) return result;
  result.found = true;
  result.length = g_[goal_index];
  for (int at = goal_index; at != -1; at = parent_[at]) result.path.push_back({at % map.width, at / map.width});
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

}  // namespace safepath::posix
