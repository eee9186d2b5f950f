#include "port_posix/baselines/grid_graph.h"

#include <algorithm>
#include <cmath>

namespace safepath::posix {

GridGraph build_grid_graph(const GridMap& map, double ks, double dsafe_cells) {
  GridGraph g;
  g.width = map.width;
  g.height = map.height;
  const std::size_t n = static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height);
  g.legal.assign(n, 0);
  g.cost.assign(n, static_cast<std::uint16_t>(GridGraph::kUnitCost));
  const auto blocked = [&](int x, int y) {
    return x < 0 || y < 0 || x >= map.width || y >= map.height || map.is_blocked(x, y);
  };
  // Squared distance to the nearest obstacle cell within dsafe (brute force
  // around each obstacle: set-up only).
  const int reach = ks > 0.0 && dsafe_cells > 0.0 ? static_cast<int>(std::ceil(dsafe_cells)) : 0;
  std::vector<int> nearest_sq(n, (reach + 1) * (reach + 1));
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (!map.is_blocked(x, y)) continue;
      g.cost[static_cast<std::size_t>(y) * map.width + x] = 0;
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
          const int cx = x + dx, cy = y + dy;
          if (cx < 0 || cy < 0 || cx >= map.width || cy >= map.height) continue;
          int& best = nearest_sq[static_cast<std::size_t>(cy) * map.width + cx];
          best = std::min(best, dx * dx + dy * dy);
        }
      }
    }
  }
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
      if (g.cost[i] == 0) continue;
      const double d = std::sqrt(static_cast<double>(nearest_sq[i]));
      if (reach > 0 && d < dsafe_cells) {
        const double multiplier = std::min(1.0 + ks / d, 200.0);  // 16 bits hold it
        g.cost[i] = static_cast<std::uint16_t>(std::lround(multiplier * GridGraph::kUnitCost));
      }
      std::uint8_t moves = 0;
      for (int k = 0; k < 8; ++k) {
        const int dx = kDirectionDx[k], dy = kDirectionDy[k];
        if (blocked(x + dx, y + dy)) continue;
        if (dx != 0 && dy != 0 && (blocked(x + dx, y) || blocked(x, y + dy))) continue;
        moves = static_cast<std::uint8_t>(moves | (1u << k));
      }
      g.legal[i] = moves;
    }
  }
  std::uint32_t dearest = GridGraph::kUnitCost;
  for (const std::uint16_t c : g.cost) dearest = c > dearest ? c : dearest;
  g.max_step = GridGraph::step_cost(dearest, dearest, true);
  for (int k = 0; k < 8; ++k) g.offset[k] = static_cast<std::int64_t>(kDirectionDy[k]) * map.width + kDirectionDx[k];
  return g;
}

double octile_path_length(const std::vector<Cell>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const bool diagonal = path[i].x != path[i - 1].x && path[i].y != path[i - 1].y;
    length += diagonal ? 1.4142135623730951 : 1.0;
  }
  return length;
}

}  // namespace safepath::posix
