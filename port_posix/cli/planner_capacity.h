// The planner's storage is fixed at compile time, so the host CLI carries a
// few compiled capacities and picks the smallest that holds the map.
#pragma once

#include <memory>

#include "core/plan/planner.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

using SmallPlanner = Planner<128, 128>;
using MediumPlanner = Planner<512, 512>;
using LargePlanner = Planner<1024, 1024>;
constexpr int kLargestCapacity = 1024;

// Loads the map's obstacles into a planner of any capacity.
template <typename P>
void load_obstacles(P& planner, const GridMap& map) {
  planner.resize(map.width, map.height);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (map.is_blocked(x, y)) planner.set_obstacle(Cell{x, y}, true);
    }
  }
}

// Calls fn(planner) with a heap-placed planner of the smallest capacity
// that holds a width x height map (the caller checked it fits).
template <typename Fn>
auto with_planner_for(int width, int height, Fn&& fn) {
  if (width <= SmallPlanner::kWidth && height <= SmallPlanner::kHeight) {
    auto planner = std::make_unique<SmallPlanner>();
    return fn(*planner);
  }
  if (width <= MediumPlanner::kWidth && height <= MediumPlanner::kHeight) {
    auto planner = std::make_unique<MediumPlanner>();
    return fn(*planner);
  }
  auto planner = std::make_unique<LargePlanner>();
  return fn(*planner);
}

}  // namespace safepath::posix
