// Seeded map generators for tests, benchmarks and the bundled examples.
#pragma once

#include <cstdint>
#include <random>

#include "core/plan/grid.h"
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

// The closed-loop campaign's world families (safepath eval). Every one is
// walled in and its doors and aisles are at least `door_width` cells wide.
// Rooms joined by doors, each room with a few pieces of furniture.
GridMap furnished_rooms_map(int width, int height, int room_size, int door_width, std::uint32_t seed);
// A corridor along the middle with rooms on both sides, one door each.
GridMap corridor_rooms_map(int width, int height, int corridor_width, int door_width, std::uint32_t seed);
// A warehouse: rows of shelves with aisles between them and cross aisles
// at both ends and at random gaps.
GridMap warehouse_map(int width, int height, int aisle_width, std::uint32_t seed);
// The outer border of a map made an obstacle (in place).
void wall_in(GridMap& map);

// Nearest free cell to (x, y) by Chebyshev rings; (-1, -1) if none.
Cell nearest_free(const GridMap& map, int x, int y);
// The free cell nearest to a random cell: y is drawn first, then x, in
// that order on every compiler (two draws as function arguments are
// unsequenced: GCC and Clang evaluate them in opposite orders).
Cell nearest_free_random(const GridMap& map, std::mt19937& rng);

}  // namespace safepath::posix
