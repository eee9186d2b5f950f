#include "port_posix/maps/map_generators.h"

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

namespace safepath::posix {
namespace {

GridMap empty_map(int width, int height, std::uint8_t fill) {
  GridMap map;
  map.width = width;
  map.height = height;
  map.blocked.assign(static_cast<std::size_t>(width) * height, fill);
  return map;
}

void set(GridMap& map, int x, int y, std::uint8_t v) {
  if (x >= 0 && y >= 0 && x < map.width && y < map.height) map.blocked[static_cast<std::size_t>(y) * map.width + x] = v;
}

}  // namespace

GridMap random_blocks_map(int width, int height, double density, std::uint32_t seed) {
  GridMap map = empty_map(width, height, 0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto& cell : map.blocked) cell = u(rng) < density ? 1 : 0;
  return map;
}

GridMap random_rectangles_map(int width, int height, int count, int max_side, std::uint32_t seed) {
  GridMap map = empty_map(width, height, 0);
  std::mt19937 rng(seed);
  for (int i = 0; i < count; ++i) {
    const int w = 1 + static_cast<int>(rng() % static_cast<unsigned>(max_side));
    const int h = 1 + static_cast<int>(rng() % static_cast<unsigned>(max_side));
    const int x0 = static_cast<int>(rng() % static_cast<unsigned>(width));
    const int y0 = static_cast<int>(rng() % static_cast<unsigned>(height));
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) set(map, x, y, 1);
  }
  return map;
}

GridMap maze_map(int width, int height, int corridor, std::uint32_t seed) {
  GridMap map = empty_map(width, height, 1);
  const int pitch = corridor + 1;
  const int cols = (width - 1) / pitch;
  const int rows = (height - 1) / pitch;
  if (cols < 1 || rows < 1) return empty_map(width, height, 0);
  std::mt19937 rng(seed);
  std::vector<char> visited(static_cast<std::size_t>(cols) * rows, 0);
  auto carve_room = [&](int cx, int cy) {
    for (int y = 0; y < corridor; ++y)
      for (int x = 0; x < corridor; ++x) set(map, 1 + cx * pitch + x, 1 + cy * pitch + y, 0);
  };
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  visited[0] = 1;
  carve_room(0, 0);
  while (!stack.empty()) {
    const auto [cx, cy] = stack.back();
    int options[4];
    int n = 0;
    const int dx[4] = {1, -1, 0, 0};
    const int dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = cx + dx[k];
      const int ny = cy + dy[k];
      if (nx >= 0 && ny >= 0 && nx < cols && ny < rows && !visited[static_cast<std::size_t>(ny) * cols + nx])
        options[n++] = k;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int k = options[rng() % static_cast<unsigned>(n)];
    const int nx = cx + dx[k];
    const int ny = cy + dy[k];
    visited[static_cast<std::size_t>(ny) * cols + nx] = 1;
    carve_room(nx, ny);
    // Open the wall between the two rooms.
    for (int t = 0; t < corridor; ++t) {
      if (dx[k] != 0)
        set(map, 1 + std::max(cx, nx) * pitch - 1, 1 + cy * pitch + t, 0);
      else
        set(map, 1 + cx * pitch + t, 1 + std::max(cy, ny) * pitch - 1, 0);
    }
    stack.push_back({nx, ny});
  }
  return map;
}

GridMap rooms_map(int width, int height, int room_size, int door_width, std::uint32_t seed) {
  GridMap map = empty_map(width, height, 0);
  std::mt19937 rng(seed);
  const int pitch = room_size + 1;
  for (int x = pitch; x < width; x += pitch)
    for (int y = 0; y < height; ++y) set(map, x, y, 1);
  for (int y = pitch; y < height; y += pitch)
    for (int x = 0; x < width; ++x) set(map, x, y, 1);
  // One door in every wall segment between two rooms.
  for (int wy = 0; wy * pitch < height; ++wy) {
    for (int wx = 0; wx * pitch < width; ++wx) {
      const int room_x = wx * pitch;
      const int room_y = wy * pitch;
      const int span = std::max(1, room_size - door_width);
      if (room_x + pitch < width) {  // door in the wall to the east
        const int d = room_y + 1 + static_cast<int>(rng() % static_cast<unsigned>(span));
        for (int t = 0; t < door_width; ++t) set(map, room_x + pitch, d + t, 0);
      }
      if (room_y + pitch < height) {  // door in the wall to the south
        const int d = room_x + 1 + static_cast<int>(rng() % static_cast<unsigned>(span));
        for (int t = 0; t < door_width; ++t) set(map, d + t, room_y + pitch, 0);
      }
    }
  }
  // Re-close wall crossings so doors never open at a corner post.
  for (int x = pitch; x < width; x += pitch)
    for (int y = pitch; y < height; y += pitch) set(map, x, y, 1);
  return map;
}

GridMap u_traps_map(int width, int height, int count, std::uint32_t seed) {
  GridMap map = empty_map(width, height, 0);
  std::mt19937 rng(seed);
  for (int i = 0; i < count; ++i) {
    const int w = 5 + static_cast<int>(rng() % static_cast<unsigned>(std::max(1, width / 3)));
    const int h = 5 + static_cast<int>(rng() % static_cast<unsigned>(std::max(1, height / 3)));
    const int x0 = static_cast<int>(rng() % static_cast<unsigned>(width));
    const int y0 = static_cast<int>(rng() % static_cast<unsigned>(height));
    const int open_side = static_cast<int>(rng() % 4);  // 0 top, 1 bottom, 2 left, 3 right
    for (int x = x0; x < x0 + w; ++x) {
      if (open_side != 0) set(map, x, y0, 1);
      if (open_side != 1) set(map, x, y0 + h - 1, 1);
    }
    for (int y = y0; y < y0 + h; ++y) {
      if (open_side != 2) set(map, x0, y, 1);
      if (open_side != 3) set(map, x0 + w - 1, y, 1);
    }
  }
  return map;
}

GridMap spiral_map(int width, int height, int gap, std::uint32_t seed) {
  GridMap map = empty_map(width, height, 0);
  std::mt19937 rng(seed);
  const int pitch = gap + 1;
  // Walls on concentric square rings, each ring opened at a corner that
  // rotates, so the way in winds round the centre.
  int ring = 0;
  for (int inset = pitch; 2 * inset < std::min(width, height) - pitch; inset += pitch, ++ring) {
    const int x0 = inset, y0 = inset, x1 = width - 1 - inset, y1 = height - 1 - inset;
    for (int x = x0; x <= x1; ++x) {
      set(map, x, y0, 1);
      set(map, x, y1, 1);
    }
    for (int y = y0; y <= y1; ++y) {
      set(map, x0, y, 1);
      set(map, x1, y, 1);
    }
    const int corner = (ring + static_cast<int>(seed % 4)) % 4;
    for (int t = 1; t <= gap; ++t) {
      switch (corner) {
        case 0:
          set(map, x0 + t, y0, 0);
          break;
        case 1:
          set(map, x1, y0 + t, 0);
          break;
        case 2:
          set(map, x1 - t, y1, 0);
          break;
        default:
          set(map, x0, y1 - t, 0);
          break;
      }
    }
  }
  (void)rng;
  return map;
}

void wall_in(GridMap& map) {
  for (int x = 0; x < map.width; ++x) {
    set(map, x, 0, 1);
    set(map, x, map.height - 1, 1);
  }
  for (int y = 0; y < map.height; ++y) {
    set(map, 0, y, 1);
    set(map, map.width - 1, y, 1);
  }
}

GridMap furnished_rooms_map(int width, int height, int room_size, int door_width, std::uint32_t seed) {
  GridMap map = rooms_map(width, height, room_size, door_width, seed);
  std::mt19937 rng(seed ^ 0x9e3779b9u);
  const int pitch = room_size + 1;
  // Furniture stands clear of the room's walls by a door width, so every
  // door stays reachable from the room's middle.
  const int keep_clear = door_width;
  const int inner = room_size - 2 * keep_clear;
  for (int room_y = 0; room_y < height && inner > 2; room_y += pitch) {
    for (int room_x = 0; room_x < width; room_x += pitch) {
      const int pieces = 1 + static_cast<int>(rng() % 2u);
      for (int p = 0; p < pieces; ++p) {
        const int w = 2 + static_cast<int>(rng() % static_cast<unsigned>(std::max(1, inner / 2)));
        const int h = 2 + static_cast<int>(rng() % static_cast<unsigned>(std::max(1, inner / 2)));
        const int x0 =
            room_x + 1 + keep_clear + static_cast<int>(rng() % static_cast<unsigned>(std::max(1, inner - w)));
        const int y0 =
            room_y + 1 + keep_clear + static_cast<int>(rng() % static_cast<unsigned>(std::max(1, inner - h)));
        for (int y = y0; y < y0 + h; ++y)
          for (int x = x0; x < x0 + w; ++x) set(map, x, y, 1);
      }
    }
  }
  wall_in(map);
  return map;
}

GridMap corridor_rooms_map(int width, int height, int corridor_width, int door_width, std::uint32_t seed) {
  GridMap map = empty_map(width, height, 0);
  std::mt19937 rng(seed);
  const int top = (height - corridor_width) / 2 - 1;  // the corridor's upper wall row
  const int bottom = top + corridor_width + 1;        // its lower wall row
  for (int x = 0; x < width; ++x) {
    set(map, x, top, 1);
    set(map, x, bottom, 1);
  }
  // Rooms of random width along both sides, one door each into the corridor.
  for (int side = 0; side < 2; ++side) {
    const int wall_row = side == 0 ? top : bottom;
    int x = 0;
    while (x < width - 1) {
      const int room_width = door_width + 6 + static_cast<int>(rng() % static_cast<unsigned>(door_width + 6));
      const int next = std::min(width - 1, x + room_width + 1);
      const int y0 = side == 0 ? 0 : bottom;
      const int y1 = side == 0 ? top : height - 1;
      for (int y = y0; y <= y1; ++y) set(map, next, y, 1);
      const int span = std::max(1, next - x - 1 - door_width);
      const int door = x + 1 + static_cast<int>(rng() % static_cast<unsigned>(span));
      for (int t = 0; t < door_width && door + t < next; ++t) set(map, door + t, wall_row, 0);
      x = next;
    }
  }
  wall_in(map);
  return map;
}

GridMap warehouse_map(int width, int height, int aisle_width, std::uint32_t seed) {
  GridMap map = empty_map(width, height, 0);
  std::mt19937 rng(seed);
  constexpr int kShelfDepth = 3;
  const int end_aisle = aisle_width + 1;  // cross aisles at both ends
  for (int y = aisle_width + 1; y + kShelfDepth < height - aisle_width; y += kShelfDepth + aisle_width) {
    // A row of shelves, broken by one cross aisle at a random place.
    const int gap = end_aisle + aisle_width +
                    static_cast<int>(rng() % static_cast<unsigned>(std::max(1, width - 4 * end_aisle - aisle_width)));
    for (int x = end_aisle; x < width - end_aisle; ++x) {
      if (x >= gap && x < gap + aisle_width) continue;
      for (int d = 0; d < kShelfDepth; ++d) set(map, x, y + d, 1);
    }
  }
  wall_in(map);
  return map;
}

Cell nearest_free(const GridMap& map, int x, int y) {
  const int limit = std::max(map.width, map.height);
  for (int r = 0; r <= limit; ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const int cx = x + dx;
        const int cy = y + dy;
        if (cx >= 0 && cy >= 0 && cx < map.width && cy < map.height && !map.is_blocked(cx, cy)) return {cx, cy};
      }
    }
  }
  return {-1, -1};
}

Cell nearest_free_random(const GridMap& map, std::mt19937& rng) {
  const int y = static_cast<int>(rng() % static_cast<std::uint32_t>(map.height));
  const int x = static_cast<int>(rng() % static_cast<std::uint32_t>(map.width));
  return nearest_free(map, x, y);
}

}  // namespace safepath::posix
