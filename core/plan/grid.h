// Grid geometry: a W x H map stored with a one-cell sentinel border so that
// neighbour look-ups never need bounds checks and never wrap across rows.
// Coordinates follow the MovingAI convention: x = column, y = row, (0,0) is
// the top-left cell.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace safepath {

struct Cell {
  std::int32_t x;
  std::int32_t y;
};

constexpr bool operator==(Cell a, Cell b) { return a.x == b.x && a.y == b.y; }
constexpr bool operator!=(Cell a, Cell b) { return !(a == b); }

// 8-connectivity (the paper's d = 4). Directions 0-3 are orthogonal, 4-7
// diagonal; a diagonal move needs both orthogonal cells it passes free.
constexpr int kNeighbourCount = 8;
constexpr int kOrthogonalCount = 4;
constexpr int kDirectionDx[kNeighbourCount] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDirectionDy[kNeighbourCount] = {0, 0, 1, -1, 1, -1, 1, -1};

template <int W, int H>
struct GridShape {
  static_assert(W >= 1 && H >= 1, "grid must have at least one cell");
  static constexpr int kWidth = W;
  static constexpr int kHeight = H;
  static constexpr std::int32_t kStride = W + 2;  // padded row length
  static constexpr std::size_t kPaddedCells = static_cast<std::size_t>(W + 2) * static_cast<std::size_t>(H + 2);
  static constexpr std::size_t kCells = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);

  // Narrowest index type that addresses every padded cell (plus a sentinel).
  using Index = std::conditional_t<(kPaddedCells < 0xFFFFu), std::uint16_t, std::uint32_t>;
  static constexpr Index kNoIndex = static_cast<Index>(~Index{0});

  static constexpr std::int32_t kOffset[kNeighbourCount] = {1,           -1,           kStride,     -kStride,
                                                            kStride + 1, -kStride + 1, kStride - 1, -kStride - 1};

  static constexpr bool contains(Cell c) { return c.x >= 0 && c.y >= 0 && c.x < W && c.y < H; }
  static constexpr Index index(Cell c) { return static_cast<Index>((c.y + 1) * kStride + (c.x + 1)); }
  static constexpr Cell cell(std::size_t padded_index) {
    return Cell{static_cast<std::int32_t>(padded_index % kStride) - 1,
                static_cast<std::int32_t>(padded_index / kStride) - 1};
  }
  static constexpr bool is_border(std::size_t padded_index) {
    const std::size_t x = padded_index % kStride;
    const std::size_t y = padded_index / kStride;
    return x == 0 || y == 0 || x == static_cast<std::size_t>(W + 1) || y == static_cast<std::size_t>(H + 1);
  }
};

// Per-cell flag bits kept in one byte.
namespace cell_flag {
constexpr std::uint8_t kObstacle = 1u << 0;  // obstacle in the map (or the border)
constexpr std::uint8_t kGrown = 1u << 1;     // free in the map but closer than the robot radius
constexpr std::uint8_t kBlocked = kObstacle | kGrown;
constexpr std::uint8_t kReached = 1u << 2;  // reached by the CDT search from the current goal
constexpr std::uint8_t kProven = 1u << 3;   // the robot's centre has been here: never grown into C-space
constexpr std::uint8_t kDiagonalShift = 4;  // bits 4..7: diagonal direction 4..7 is legal
constexpr std::uint8_t diagonal_bit(int direction) {
  return static_cast<std::uint8_t>(1u << (kDiagonalShift + direction - kOrthogonalCount));
}
}  // namespace cell_flag

}  // namespace safepath
