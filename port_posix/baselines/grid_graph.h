// The 8-connected grid the baselines search, built once per map outside
// their timed part (as a costmap is for ROS's planners): each free cell's
// legal moves (no corner cutting, the HNN planner's rule) and its cost
// multiplier, 1 in open space and 1 + ks / d closer than dsafe cells to an
// obstacle (d: centre distance to the nearest obstacle cell, in cells),
// the shape of the HNN's safety term. A step costs its length times the
// mean of its two cells' multipliers, in integer units: 512 for a straight
// step in open space, 724 for a diagonal one. Host only.
#pragma once

#include <cstdint>
#include <vector>

#include "core/plan/grid.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

struct GridGraph {
  static constexpr std::uint32_t kUnitCost = 256;  // a multiplier of 1
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> legal;  // bit k: the move in direction k (kDirectionDx/Dy) is legal
  std::vector<std::uint16_t> cost;  // multiplier x kUnitCost; 0 for an obstacle

  std::uint32_t index(Cell c) const {
    return static_cast<std::uint32_t>(c.y) * static_cast<std::uint32_t>(width) + c.x;
  }
  Cell cell(std::uint32_t i) const {
    return Cell{static_cast<std::int32_t>(i % static_cast<std::uint32_t>(width)),
                static_cast<std::int32_t>(i / static_cast<std::uint32_t>(width))};
  }
  std::uint32_t max_step = 0;  // the dearest step: a diagonal between two of the dearest cells
  // The index of the neighbour in direction k (kDirectionDx/Dy) of cell i;
  // only for a move the legal bits allow, which keeps it inside the map.
  std::uint32_t neighbour(std::uint32_t i, int k) const {
    return static_cast<std::uint32_t>(static_cast<std::int64_t>(i) + offset[k]);
  }
  std::int64_t offset[8] = {};  // row-major index steps of the 8 directions
  bool free(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height && cost[index(c)] != 0; }
  // The cost of the step between cells a and b, straight or diagonal.
  static std::uint32_t step_cost(std::uint32_t cost_a, std::uint32_t cost_b, bool diagonal) {
    const std::uint32_t straight = cost_a + cost_b;
    return diagonal ? (straight * 181u + 64u) >> 7 : straight;  // 181 / 128 = sqrt(2) to 0.01%
  }
};

// ks = 0 (or dsafe = 0): every free cell costs 1, the shortest path.
GridGraph build_grid_graph(const GridMap& map, double ks, double dsafe_cells);

// The octile length (cells) of a path.
double octile_path_length(const std::vector<Cell>& path);

}  // namespace safepath::posix
