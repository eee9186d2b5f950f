// Independent reference implementations for the tests: brute-force EDT,
// 4-connected BFS, octile Dijkstra, and a dense double-precision HNN solver.
// None of them shares code with core/.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "port_posix/maps/grid_map.h"

namespace safepath::test {

using posix::GridMap;

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

inline bool free_at(const GridMap& m, int x, int y) {
  return x >= 0 && y >= 0 && x < m.width && y < m.height && !m.is_blocked(x, y);
}

inline bool legal_move(const GridMap& m, int x, int y, int k) {
  const int nx = x + kDx[k];
  const int ny = y + kDy[k];
  if (!free_at(m, x, y) || !free_at(m, nx, ny)) return false;
  if (k >= 4) return free_at(m, nx, y) && free_at(m, x, ny);
  return true;
}

// Squared distance from every cell to the nearest obstacle or outside cell.
inline std::vector<double> brute_force_edt(const GridMap& m) {
  std::vector<double> out(static_cast<std::size_t>(m.width) * m.height, 0.0);
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      if (m.is_blocked(x, y)) continue;
      double best = std::numeric_limits<double>::infinity();
      for (int oy = -1; oy <= m.height; ++oy) {
        for (int ox = -1; ox <= m.width; ++ox) {
          const bool obstacle = ox < 0 || oy < 0 || ox >= m.width || oy >= m.height || m.is_blocked(ox, oy);
          if (!obstacle) continue;
          const double d = double(ox - x) * (ox - x) + double(oy - y) * (oy - y);
          if (d < best) best = d;
        }
      }
      out[static_cast<std::size_t>(y) * m.width + x] = best;
    }
  }
  return out;
}

// 4-connected BFS distances from (gx, gy); -1 where unreachable. Neighbour
// order E, W, S, N, so the queue order equals the planner's CDT order.
inline std::vector<int> bfs4(const GridMap& m, int gx, int gy, std::vector<int>* order = nullptr) {
  std::vector<int> dist(static_cast<std::size_t>(m.width) * m.height, -1);
  if (!free_at(m, gx, gy)) return dist;
  std::vector<int> queue = {gy * m.width + gx};
  dist[queue[0]] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int c = queue[head];
    const int x = c % m.width;
    const int y = c / m.width;
    for (int k = 0; k < 4; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (!free_at(m, nx, ny)) continue;
      const int j = ny * m.width + nx;
      if (dist[j] >= 0) continue;
      dist[j] = dist[c] + 1;
      queue.push_back(j);
    }
  }
  if (order) *order = queue;
  return dist;
}

// Octile shortest-path length (no corner cutting); infinity if none.
inline double dijkstra_octile(const GridMap& m, int sx, int sy, int gx, int gy) {
  const std::size_t n = static_cast<std::size_t>(m.width) * m.height;
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  if (!free_at(m, sx, sy) || !free_at(m, gx, gy)) return g[0];
  g[static_cast<std::size_t>(sy) * m.width + sx] = 0.0;
  open.push({0.0, sy * m.width + sx});
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > g[c]) continue;
    const int x = c % m.width;
    const int y = c / m.width;
    if (x == gx && y == gy) return d;
    for (int k = 0; k < 8; ++k) {
      if (!legal_move(m, x, y, k)) continue;
      const int j = (y + kDy[k]) * m.width + (x + kDx[k]);
      const double nd = d + (k < 4 ? 1.0 : std::sqrt(2.0));
      if (nd < g[j]) {
        g[j] = nd;
        open.push({nd, j});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

struct ReferenceParams {
  double A = 32, m = 1, I = 1, ks = 5, dsafe = 5;
};

// The HNN equilibrium in plain double: Gauss-Seidel in the given order
// (cell indices), `sweeps` times, from x = 0. Small maps only (double
// underflows after ~1000 bits of decay).
inline std::vector<double> reference_field(const GridMap& m, int gx, int gy, const ReferenceParams& p,
                                           const std::vector<int>& order, int sweeps) {
  const std::vector<double> edt = brute_force_edt(m);
  const double b = 2.0 * p.m * 4.0 / p.A;
  std::vector<double> x(static_cast<std::size_t>(m.width) * m.height, 0.0);
  for (int s = 0; s < sweeps; ++s) {
    for (int c : order) {
      const int cx = c % m.width;
      const int cy = c / m.width;
      const double d = std::sqrt(edt[c]);
      const double ws = (d > 0 && d < p.dsafe) ? std::pow(b, p.ks / d) : 1.0;
      double sum = 0.0;
      for (int k = 0; k < 8; ++k) {
        if (!legal_move(m, cx, cy, k)) continue;
        const double w0 = k < 4 ? 1.0 : std::pow(b, 0.414);
        sum += w0 * x[static_cast<std::size_t>(cy + kDy[k]) * m.width + cx + kDx[k]];
      }
      double v = p.m / p.A * ws * sum;
      if (cx == gx && cy == gy) v += p.I / p.A;
      x[c] = v;
    }
  }
  return x;
}

}  // namespace safepath::test
