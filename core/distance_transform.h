// Exact Euclidean distance transform in O(N) (Meijster, Roerdink & Hesselink,
// 2000): each cell's squared distance, in cells^2, to the nearest obstacle
// cell. The sentinel border counts as obstacle, so the map edge is a wall.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/grid.h"

namespace safepath {

template <int W, int H>
struct DistanceTransformTraits {
  // The nearest obstacle is never further than the nearest border along
  // the shorter axis, so squared distances are bounded by this.
  static constexpr std::uint32_t kMaxDistanceCells = static_cast<std::uint32_t>((W < H ? W : H) / 2 + 1);
  static constexpr std::uint64_t kMaxSquared =
      static_cast<std::uint64_t>(kMaxDistanceCells) * kMaxDistanceCells;
  static constexpr bool kFitsU16 = kMaxSquared <= 0xFFFFu && (H + 2) <= 0xFFFF;
  using DistSq = std::conditional_t<kFitsU16, std::uint16_t, std::uint32_t>;
};

template <int W, int H>
class DistanceTransform {
 public:
  using Shape = GridShape<W, H>;
  using DistSq = typename DistanceTransformTraits<W, H>::DistSq;

  // flags: padded cell flags (cell_flag::kObstacle marks obstacles, the
  // border included). dist_sq: padded output, 0 on obstacles.
  void compute(const std::uint8_t* flags, DistSq* dist_sq) {
    constexpr std::int32_t kStride = Shape::kStride;
    constexpr std::int32_t kRows = H + 2;
    // Phase 1: vertical distance g to the nearest obstacle in the column,
    // done row by row so memory is walked in order.
    for (std::int32_t x = 0; x < kStride; ++x) {
      dist_sq[x] = (flags[x] & cell_flag::kObstacle) ? 0 : static_cast<DistSq>(kRows);
    }
    for (std::int32_t y = 1; y < kRows; ++y) {
      const std::size_t row = static_cast<std::size_t>(y) * kStride;
      for (std::int32_t x = 0; x < kStride; ++x) {
        const std::size_t i = row + static_cast<std::size_t>(x);
        dist_sq[i] = (flags[i] & cell_flag::kObstacle)
                         ? DistSq{0}
                         : static_cast<DistSq>(dist_sq[i - kStride] + 1u);
      }
    }
    for (std::int32_t y = kRows - 2; y >= 0; --y) {
      const std::size_t row = static_cast<std::size_t>(y) * kStride;
      for (std::int32_t x = 0; x < kStride; ++x) {
        const std::size_t i = row + static_cast<std::size_t>(x);
        const DistSq below = static_cast<DistSq>(dist_sq[i + kStride] + 1u);
        if (below < dist_sq[i]) dist_sq[i] = below;
      }
    }
    // Phase 2: lower envelope of the parabolas (x - i)^2 + g(i)^2 per row.
    for (std::int32_t y = 0; y < kRows; ++y) {
      DistSq* row = dist_sq + static_cast<std::size_t>(y) * kStride;
      for (std::int32_t x = 0; x < kStride; ++x) column_distance_[x] = row[x];
      std::int32_t q = 0;
      envelope_site_[0] = 0;
      envelope_start_[0] = 0;
      for (std::int32_t u = 1; u < kStride; ++u) {
        while (q >= 0 && parabola(envelope_start_[q], envelope_site_[q]) >
                             parabola(envelope_start_[q], u)) {
          --q;
        }
        if (q < 0) {
          q = 0;
          envelope_site_[0] = u;
        } else {
          const std::int64_t w = 1 + separation(envelope_site_[q], u);
          if (w < kStride) {
            ++q;
            envelope_site_[q] = u;
            envelope_start_[q] = static_cast<std::int32_t>(w);
          }
        }
      }
      for (std::int32_t u = kStride - 1; u >= 0; --u) {
        row[u] = static_cast<DistSq>(parabola(u, envelope_site_[q]));
        if (u == envelope_start_[q]) --q;
      }
    }
  }

 private:
  std::int64_t parabola(std::int32_t x, std::int32_t site) const {
    const std::int64_t dx = x - site;
    const std::int64_t g = column_distance_[site];
    return dx * dx + g * g;
  }
  // First x at which the parabola of site u lies below that of site i (i < u).
  std::int64_t separation(std::int32_t i, std::int32_t u) const {
    const std::int64_t gi = column_distance_[i];
    const std::int64_t gu = column_distance_[u];
    const std::int64_t num = static_cast<std::int64_t>(u) * u - static_cast<std::int64_t>(i) * i + gu * gu - gi * gi;
    return num / (2 * static_cast<std::int64_t>(u - i));
  }

  std::uint32_t column_distance_[Shape::kStride] = {};
  std::int32_t envelope_site_[Shape::kStride] = {};
  std::int32_t envelope_start_[Shape::kStride] = {};
};

}  // namespace safepath
