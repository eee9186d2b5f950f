// The planner's storage is fixed at compile time, so the host CLI carries a
// few compiled capacities and picks the smallest that holds the map.
#pragma once

#include <memory>
#include <type_traits>

#include "core/plan/planner.h"
#include "port_posix/cli/planner_capacity.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

constexpr int kLargestCapacity = 1024;

// A compiled capacity: N x N cells.
template <int N>
using Capacity = std::integral_constant<int, N>;

// Calls fn(Capacity<N>{}) with the smallest compiled capacity N (128, 512,
// 1024, at most MaxCapacity) that holds a width x height map; the caller
// checked that it fits MaxCapacity. The one place the capacities are chosen.
template <int MaxCapacity = kLargestCapacity, typename Fn>
auto with_capacity_for(int width, int height, Fn&& fn) {
  static_assert(MaxCapacity == 128 || MaxCapacity == 512 || MaxCapacity == 1024, "compiled capacities: 128, 512, 1024");
  if constexpr (MaxCapacity == 128) {
    return fn(Capacity<128>{});
  } else {
    if (width <= 128 && height <= 128) return fn(Capacity<128>{});
    if constexpr (MaxCapacity == 512) {
      return fn(Capacity<512>{});
    } else {
      if (width <= 512 && height <= 512) return fn(Capacity<512>{});
      return fn(Capacity<1024>{});
    }
  }
}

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
  return with_capacity_for(width, height, [&](auto capacity) {
    constexpr int kCells = decltype(capacity)::value;
    auto planner = std::make_unique<Planner<kCells, kCells>>();
    return fn(*planner);
  });
}

}  // namespace safepath::posix
