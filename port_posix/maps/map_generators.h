// Seeded map generators for tests, benchmarks and the bundled examples.
#pragma once

#include <cstdint>
#include <random>

#include "core/grid.h"
#include "port_posix/maps/grid_map.h"

namespace safepath::posix {

// Independent random obstacle cells with the given density.
GridMap random_blocks_map(int width, int height, double density, std::uint32_t seed);
// Rectangular obstacle blocks of random size (clutter).
GridMap random_rectangles_map(int width, int height, int count, int max_side, std::uint32_t seed);
// A perfect maze with corridors `corridor` cells wide and 1-cell walls.
GridMap maze_map(int width, int height, int corridor, std::uint32_t seed);
// A grid of rooms joined by doors, like an office floor.
GridMap rooms_map(int width, int height, int room_size, int door_width, std::uint32_t seed);

// U-shaped walls (cups) of random size and orientation: the dead ends a
// potential-field planner falls into.
GridMap u_traps_map(int width, int height, int count, std::uint32_t seed);
// A square spiral wall with 1-wide gap between turns, opening at one side.
GridMap spiral_map(int width, int height, int gap, std::uint32_t seed);

// Nearest free cell to (x, y) by Chebyshev rings; (-1, -1) if none.
Cell nearest_free(const GridMap& map, int x, int y);
// The free cell nearest to a random cell: y is drawn first, then x, in
// that order on every compiler (two draws as function arguments are
// unsequenced: GCC and Clang evaluate them in opposite orders).
Cell nearest_free_random(const GridMap& map, std::mt19937& rng);

}  // namespace safepath::posix
