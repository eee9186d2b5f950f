// Small generated maps and random free cells for the planner's property
// tests: random blocks, rooms and rectangles, sized by the seed to fit a
// planner of max_size x max_size.
#pragma once

#include <cstdint>
#include <random>

#include "core/plan/grid.h"
#include "port_posix/maps/grid_map.h"
#include "port_posix/maps/map_generators.h"

namespace safepath::test {

inline posix::GridMap generated_map(std::uint32_t seed, int max_size) {
  const int w = 20 + static_cast<int>(seed * 13 % static_cast<std::uint32_t>(max_size - 19));
  const int h = 20 + static_cast<int>(seed * 7 % static_cast<std::uint32_t>(max_size - 19));
  switch (seed % 3) {
    case 0:
      return posix::random_blocks_map(w, h, 0.10 + 0.05 * (seed % 4), seed);
    case 1:
      return posix::rooms_map(w, h, 5 + static_cast<int>(seed % 6), 1 + static_cast<int>(seed % 3), seed);
    default:
      return posix::random_rectangles_map(w, h, 8 + static_cast<int>(seed % 16), 8, seed);
  }
}

// The free cell nearest a uniformly drawn one ({-1, -1} when none).
inline Cell random_free_cell(const posix::GridMap& map, std::mt19937& rng) {
  const int x = static_cast<int>(rng() % static_cast<unsigned>(map.width));
  const int y = static_cast<int>(rng() % static_cast<unsigned>(map.height));
  return posix::nearest_free(map, x, y);
}

}  // namespace safepath::test
