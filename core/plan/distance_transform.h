// Exact Euclidean distance transform in O(N) (Meijster, Roerdink & Hesselink,
// 2000): each cell's squared distance, in cells^2, to the nearest obstacle
// cell. The sentinel border counts as obstacle, so the map edge is a wall.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/plan/grid.h"
#include "core/plan/host_clones.h"

namespace safepath {

template <int W, int H>
struct DistanceTransformTraits {
  // The nearest obstacle is never further than the nearest border along
  // the shorter axis, so squared distances are bounded by this.
  static constexpr std::uint32_t kMaxDistanceCells = static_cast<std::uint32_t>((W < H ? W : H) / 2 + 1);
  static constexpr std::uint64_t kMaxSquared = static_cast<std::uint64_t>(kMaxDistanceCells) * kMaxDistanceCells;
  static constexpr bool kFitsU16 = kMaxSquared <= 0xFFFFu && (H + 2) <= 0xFFFF;
  using DistSq = std::conditional_t<kFitsU16, std::uint16_t, std::uint32_t>;
};

// DistSqT narrower than the traits' type saturates: a stored value equal to
// the saturation (at most the type's maximum; set_saturation) means "at
// least that far" (compact planners use bytes, saturated just beyond the
// distances their parameters read).
//
// ForHost: finish rows whose nearest columns lie close by in 16-bit lanes
// (row_by_lanes), which a host's SIMD unit runs 8 or 16 cells at a time; a
// microcontroller would only pay the extra passes and the flash.
template <int W, int H, typename DistSqT = typename DistanceTransformTraits<W, H>::DistSq, bool ForHost = false>
class DistanceTransform {
 public:
  using Shape = GridShape<W, H>;
  using DistSq = DistSqT;
  static constexpr bool kSaturated = sizeof(DistSq) < sizeof(typename DistanceTransformTraits<W, H>::DistSq);
  // The largest value stored (int32 arithmetic throughout).
  static constexpr std::int32_t kTypeMax =
      sizeof(DistSq) < 4 ? static_cast<std::int32_t>(DistSq(~DistSq{0})) : std::int32_t{0x7FFFFFFF};
  static_assert(static_cast<std::uint64_t>(H + 2) <= static_cast<std::uint64_t>(DistSq(~DistSq{0})),
                "column distances must fit DistSq");

  // flags: padded cell flags (cell_flag::kObstacle marks obstacles, the
  // border included). dist_sq: padded output, 0 on obstacles. Only the
  // top-left `columns` x `rows` of the padded grid are transformed: a map
  // smaller than W x H is walled in by obstacle cells at its own edge, so
  // nothing beyond can be nearer (defaults: the whole grid).
  SAFEPATH_HOT_LOOP void compute(const std::uint8_t* flags, DistSq* dist_sq, std::int32_t columns = Shape::kStride,
                                 std::int32_t rows = H + 2) {
    constexpr std::int32_t kStride = Shape::kStride;
    const std::int32_t kRows = rows;
    // A local copy: stores through dist_sq could alias a member.
    const std::int32_t kColumns = columns;
    // Phase 1: vertical distance g to the nearest obstacle in the column,
    // done row by row so memory is walked in order (and vectorises).
    for (std::int32_t x = 0; x < kColumns; ++x) {
      dist_sq[x] = (flags[x] & cell_flag::kObstacle) ? 0 : static_cast<DistSq>(kRows);
    }
    for (std::int32_t y = 1; y < kRows; ++y) {
      const std::uint8_t* __restrict row_flags = flags + static_cast<std::size_t>(y) * kStride;
      const DistSq* __restrict up = dist_sq + static_cast<std::size_t>(y - 1) * kStride;
      DistSq* __restrict row = dist_sq + static_cast<std::size_t>(y) * kStride;
      if constexpr (ForHost) {
        // Without a branch (a mask that is 0 on obstacles): a random map's
        // obstacles mispredict, and the masked form vectorises.
        for (std::int32_t x = 0; x < kColumns; ++x) {
          const DistSq keep = static_cast<DistSq>(static_cast<unsigned>(row_flags[x] & cell_flag::kObstacle) - 1u);
          row[x] = static_cast<DistSq>(static_cast<DistSq>(up[x] + 1u) & keep);
        }
      } else {
        for (std::int32_t x = 0; x < kColumns; ++x) {
          row[x] = (row_flags[x] & cell_flag::kObstacle) ? DistSq{0} : static_cast<DistSq>(up[x] + 1u);
        }
      }
    }
    for (std::int32_t y = kRows - 2; y >= 0; --y) {
      const DistSq* __restrict down = dist_sq + static_cast<std::size_t>(y + 1) * kStride;
      DistSq* __restrict row = dist_sq + static_cast<std::size_t>(y) * kStride;
      for (std::int32_t x = 0; x < kColumns; ++x) {
        const DistSq below = static_cast<DistSq>(down[x] + 1u);
        row[x] = below < row[x] ? below : row[x];
      }
    }
    // Phase 2, per row: D(x) = min over x' of (x - x')^2 + g(x')^2.
    // Saturating on a host, column distances are clamped at reach(): a
    // cell nearer an obstacle than that has it within reach() columns
    // whose own distance is below reach() too, and every clamped candidate
    // is at least reach()^2 >= saturation, so the saturated values are the
    // same; the lanes then finish every row within reach() steps.
    [[maybe_unused]] const std::int32_t column_clamp = ForHost && top_ < kTypeMax ? reach_ : kRows;
    for (std::int32_t y = 0; y < kRows; ++y) {
      DistSq* row = dist_sq + static_cast<std::size_t>(y) * kStride;
      std::int64_t column_sum = 0;
      // Hosts: how many columns lie further than kLaneReach (a sum, so the
      // loop still vectorises).
      std::int32_t far_columns = 0;
      for (std::int32_t x = 0; x < kColumns; ++x) {
        std::int32_t g = static_cast<std::int32_t>(row[x]);
        if constexpr (ForHost) g = g < column_clamp ? g : column_clamp;
        column_distance_[x] = g;
        column_sum += column_distance_[x];
        if constexpr (ForHost) far_columns += column_distance_[x] > kLaneReach ? 1 : 0;
      }
      if constexpr (ForHost) {
        // A row with more than kLaneReach far columns has cells far from
        // every near one, or many far runs: such rows seldom finish within
        // the lanes' steps (on Milan_1_1024 trying them cost more than the
        // steps saved), so they go straight to the other passes.
        if (far_columns <= kLaneReach && row_by_lanes(row, kColumns)) continue;
      }
      if (column_sum <= kWindowBudget * kColumns) {
        row_by_window(row, kColumns);
      } else {
        row_by_envelope(row, kColumns);
      }
    }
  }

 private:
  // Rows whose mean vertical distance is small (cluttered maps) are cheaper
  // to finish by a bounded search; open rows use the lower envelope. Both
  // are exact, and the budget keeps the window search O(N) overall.
  static constexpr std::int64_t kWindowBudget = 8;

 public:
  // Saturating transforms: squared distances are stored as min(d^2, top),
  // top in [1, the type's maximum] (the default). A change of saturation
  // needs a compute() before the next update_window().
  // Hosts' 16-bit transforms saturate too when given a saturation below
  // the type's maximum: the planner's fast layout sets the largest square
  // its parameters read, and the transform then costs a few whole-row
  // steps per row (compute).
  void set_saturation(std::uint32_t top) {
    constexpr std::uint32_t kMax = static_cast<std::uint32_t>(kTypeMax);
    top_ = static_cast<std::int32_t>(top < 1 ? 1 : (top > kMax ? kMax : top));
    reach_ = reach_for(top_);
  }
  std::int32_t saturation() const { return top_; }
  // Cells beyond this distance cannot change a saturated value.
  std::int32_t reach() const { return reach_; }

  // Saturating transforms only: recomputes the cells of the rectangle
  // [x0, x1] x [y0, y1] (padded coordinates) after obstacles changed inside
  // it shrunk by reach(). Saturated values say nothing beyond reach() cells,
  // so each cell's value depends on obstacles within reach() of it only;
  // the obstacles read span the rectangle grown by reach(), clipped to the
  // top-left `columns` x `rows` (the wall ring bounds it). Same values as
  // compute() on those cells, at a cost that grows with the rectangle.
  void update_window(const std::uint8_t* flags, DistSq* dist_sq, std::int32_t x0, std::int32_t y0, std::int32_t x1,
                     std::int32_t y1, std::int32_t columns, std::int32_t rows) {
    static_assert(kSaturated && sizeof(DistSq) == 1, "windowed updates need saturating byte distances");
    constexpr std::int32_t kStride = Shape::kStride;
    const std::int32_t reach = reach_;
    const std::int32_t cx0 = x0 - reach < 0 ? 0 : x0 - reach;
    const std::int32_t cx1 = x1 + reach > columns - 1 ? columns - 1 : x1 + reach;
    const std::int32_t cy0 = y0 - reach < 0 ? 0 : y0 - reach;
    const std::int32_t cy1 = y1 + reach > rows - 1 ? rows - 1 : y1 + reach;
    const auto obstacle = [flags](std::int32_t x, std::int32_t y) {
      return (flags[static_cast<std::size_t>(y) * kStride + static_cast<std::size_t>(x)] & cell_flag::kObstacle) != 0;
    };
    // Per column: rows since the last obstacle above (clamped at reach),
    // and the next obstacle row at or below (-1: none found yet) from a
    // forward scan that never moves back, so O(1) per cell over the window.
    for (std::int32_t x = cx0; x <= cx1; ++x) {
      std::int32_t up = reach;
      for (std::int32_t y = cy0; y < y0; ++y) up = obstacle(x, y) ? 0 : (up < reach ? up + 1 : reach);
      window_up_[x] = up;
      window_below_[x] = -1;
      window_scanned_[x] = y0 - 1;
    }
    const std::int32_t segment = cx1 - cx0 + 1;
    for (std::int32_t y = y0; y <= y1; ++y) {
      for (std::int32_t x = cx0; x <= cx1; ++x) {
        window_up_[x] = obstacle(x, y) ? 0 : (window_up_[x] < reach ? window_up_[x] + 1 : reach);
        if (window_below_[x] >= 0 && window_below_[x] < y) window_below_[x] = -1;  // passed it
        if (window_below_[x] < 0) {
          const std::int32_t last = y + reach < cy1 ? y + reach : cy1;
          std::int32_t r = window_scanned_[x] + 1 > y ? window_scanned_[x] + 1 : y;
          for (; r <= last && window_below_[x] < 0; ++r) {
            if (obstacle(x, r)) window_below_[x] = r;
          }
          window_scanned_[x] = r - 1 > window_scanned_[x] ? r - 1 : window_scanned_[x];
        }
        const std::int32_t down = window_below_[x] >= 0 ? window_below_[x] - y : reach;
        const std::int32_t g = window_up_[x] < down ? window_up_[x] : down;
        column_distance_[x - cx0] = g < reach ? g : reach;
      }
      DistSq* row = dist_sq + static_cast<std::size_t>(y) * kStride;
      // The row pass over the window's columns (the margins supply column
      // distances) for the rectangle's cells only, then those back.
      row_by_window(window_row_, segment, x0 - cx0, x1 - cx0);
      for (std::int32_t x = x0; x <= x1; ++x) row[x] = window_row_[x - cx0];
    }
  }

 private:
  // The row pass as whole-row steps: for d = 1, 2, ... every cell takes
  // min(best, d^2 + g(x - d)^2, d^2 + g(x + d)^2), which stops being able to
  // lower any cell once d^2 reaches the row's largest best. Exact when it
  // stops within kLaneReach steps (returns true); otherwise the row is left
  // to the other passes (returns false). Squares above kLaneFar are held as
  // kLaneFar, which a finished row never reads: its largest best is at most
  // (kLaneReach + 1)^2, so every cell's best came from an unclamped
  // candidate. 100 steps: on Milan_1_1024 (wide streets) the EDT took 3.8 ms
  // with them against 5.5 with 32 (AVX2; 5.2 against 6.3 ms with SSE2), the
  // 512 x 512 maps the same within a few per cent.
  static constexpr std::int32_t kLaneReach = 100;
  static constexpr std::int16_t kLaneFar = 16383;
  static constexpr std::int32_t kLanePad = kLaneReach + 1;
  static_assert((kLaneReach + 1) * (kLaneReach + 1) < kLaneFar, "a finished row's bests must lie below the clamp");
  static_assert(kLaneFar + kLaneReach * kLaneReach <= 32767, "a candidate must fit int16");
  SAFEPATH_HOT_LOOP bool row_by_lanes(DistSq* row, const std::int32_t columns) {
    // Columns beyond the row read as far (the wall ring ends every row).
    std::int16_t* const square = lane_square_ + kLanePad;
    for (std::int32_t x = -kLanePad; x < 0; ++x) square[x] = kLaneFar;
    for (std::int32_t x = columns; x < columns + kLanePad; ++x) square[x] = kLaneFar;
    std::int16_t top = 0;
    for (std::int32_t x = 0; x < columns; ++x) {
      const std::int32_t g = column_distance_[x];
      square[x] = static_cast<std::int16_t>(g < 128 ? g * g : kLaneFar);  // 127^2 < kLaneFar
      lane_best_[x] = square[x];
      top = square[x] > top ? square[x] : top;
    }
    std::int32_t d = 1;
    for (; d <= kLaneReach && d * d < top; ++d) {
      const std::int16_t d_square = static_cast<std::int16_t>(d * d);
      const std::int16_t* __restrict left = square - d;
      const std::int16_t* __restrict right = square + d;
      std::int16_t* __restrict best = lane_best_;
      std::int16_t next_top = 0;
      for (std::int32_t x = 0; x < columns; ++x) {
        const std::int16_t nearer = left[x] < right[x] ? left[x] : right[x];
        const std::int16_t candidate = static_cast<std::int16_t>(nearer + d_square);
        const std::int16_t b = candidate < best[x] ? candidate : best[x];
        best[x] = b;
        next_top = b > next_top ? b : next_top;
      }
      top = next_top;
    }
    if (d * d < top) return false;
    // The saturation in a local: the stores cannot change it (vectorises).
    const std::int16_t* __restrict best = lane_best_;
    const std::int32_t top_value = top_;
    for (std::int32_t x = 0; x < columns; ++x) {
      const std::int32_t b = best[x];
      row[x] = static_cast<DistSq>(b < top_value ? b : top_value);
    }
    return true;
  }

  // Only x' with |x - x'| < g(x) can beat g(x)^2, and the border columns
  // (g = 0) bound the search at the row ends. Writes row[first..last].
  // Saturating transforms first find, per column, how far the nearest
  // column closer than saturation lies: beyond that reach every candidate
  // is saturated, so open cells (most of an unknown-as-free map) cost O(1).
  void row_by_window(DistSq* row, const std::int32_t columns, std::int32_t first = 0, std::int32_t last = -1) {
    if (last < 0) last = columns - 1;
    for (std::int32_t x = 0; x < columns; ++x) column_square_[x] = column_distance_[x] * column_distance_[x];
    if constexpr (kSaturated) {
      const std::int32_t top = top_;
      // near_gap_[x]: distance from x to the nearest column whose own
      // square is below saturation (kFar, beyond any reach, when none).
      constexpr std::int32_t kFar = 1 << 20;
      std::int32_t gap = kFar;
      for (std::int32_t x = 0; x < columns; ++x) {
        gap = column_square_[x] < top ? 0 : (gap < kFar ? gap + 1 : kFar);
        near_gap_[x] = gap;
      }
      gap = kFar;
      for (std::int32_t x = columns - 1; x >= 0; --x) {
        gap = column_square_[x] < top ? 0 : (gap < kFar ? gap + 1 : kFar);
        if (gap < near_gap_[x]) near_gap_[x] = gap;
      }
      for (std::int32_t x = first; x <= last; ++x) {
        // d^2 >= top to every unsaturated column: every candidate saturates.
        if (near_gap_[x] >= reach_) {  // so gap^2 >= reach^2 >= top
          row[x] = static_cast<DistSq>(top);
          continue;
        }
        row[x] = saturate(search_row(x, columns));
      }
      return;
    }
    for (std::int32_t x = first; x <= last; ++x) row[x] = saturate(search_row(x, columns));
  }

  // min over |d| <= g(x) of d^2 + g(x + d)^2, stopping once d^2 cannot win.
  std::int32_t search_row(std::int32_t x, std::int32_t columns) const {
    std::int32_t best = column_square_[x];
    const std::int32_t reach = x < columns - 1 - x ? x : columns - 1 - x;
    const std::int32_t limit = column_distance_[x] < reach ? column_distance_[x] : reach;
    for (std::int32_t d = 1; d <= limit && d * d < best; ++d) {
      const std::int32_t left = d * d + column_square_[x - d];
      const std::int32_t right = d * d + column_square_[x + d];
      const std::int32_t nearer = left < right ? left : right;
      best = nearer < best ? nearer : best;
    }
    return best;
  }

  // Meijster's lower envelope of the parabolas (x - i)^2 + g(i)^2.
  void row_by_envelope(DistSq* row, const std::int32_t columns) {
    const std::int32_t kStride = columns;
    std::int32_t q = 0;
    envelope_site_[0] = 0;
    envelope_start_[0] = 0;
    for (std::int32_t u = 1; u < kStride; ++u) {
      while (q >= 0 && parabola(envelope_start_[q], envelope_site_[q]) > parabola(envelope_start_[q], u)) {
        --q;
      }
      if (q < 0) {
        q = 0;
        envelope_site_[0] = u;
      } else {
        const std::int32_t w = 1 + separation(envelope_site_[q], u);
        if (w < kStride) {
          ++q;
          envelope_site_[q] = u;
          envelope_start_[q] = w;
        }
      }
    }
    for (std::int32_t u = kStride - 1; u >= 0; --u) {
      row[u] = saturate(parabola(u, envelope_site_[q]));
      if (u == envelope_start_[q]) --q;
    }
  }

  // Every term stays below 2 * (W + H + 4)^2, which int32 holds for the
  // grids this planner is meant for.
  static_assert(2.0 * (W + H + 4.0) * (W + H + 4.0) < 2147483647.0, "grid too large for int32 EDT arithmetic");

  DistSq saturate(std::int32_t squared) const {
    if (kSaturated || ForHost) return static_cast<DistSq>(squared < top_ ? squared : top_);
    return static_cast<DistSq>(squared);
  }

  std::int32_t parabola(std::int32_t x, std::int32_t site) const {
    const std::int32_t dx = x - site;
    const std::int32_t g = column_distance_[site];
    return dx * dx + g * g;
  }
  // First x at which the parabola of site u lies below that of site i (i < u).
  std::int32_t separation(std::int32_t i, std::int32_t u) const {
    const std::int32_t gi = column_distance_[i];
    const std::int32_t gu = column_distance_[u];
    return (u * u - i * i + gu * gu - gi * gi) / (2 * (u - i));
  }

  // The least reach with reach^2 >= top.
  static constexpr std::int32_t reach_for(std::int32_t top) {
    std::int32_t reach = 1;
    while (reach * reach < top) ++reach;
    return reach;
  }
  std::int32_t top_ = kTypeMax;
  std::int32_t reach_ = kSaturated || (ForHost && sizeof(DistSq) < 4) ? reach_for(top_) : 0;
  std::int32_t column_distance_[Shape::kStride] = {};
  // update_window's per-column scan state and row scratch (byte
  // distances only; one element for the other types).
  static constexpr std::size_t kWindowColumns = kSaturated ? Shape::kStride : 1;
  std::int32_t window_up_[kWindowColumns] = {};
  std::int32_t window_below_[kWindowColumns] = {};
  std::int32_t window_scanned_[kWindowColumns] = {};
  DistSq window_row_[kWindowColumns] = {};
  std::int32_t column_square_[Shape::kStride] = {};
  std::int32_t near_gap_[kWindowColumns] = {};  // saturating transforms only
  // row_by_lanes' squares (with kLanePad far cells either side) and bests
  // (hosts only; one element otherwise).
  static constexpr std::size_t kLaneColumns = ForHost ? Shape::kStride + 2 * kLanePad : 1;
  std::int16_t lane_square_[kLaneColumns] = {};
  std::int16_t lane_best_[kLaneColumns] = {};
  std::int32_t envelope_site_[Shape::kStride] = {};
  std::int32_t envelope_start_[Shape::kStride] = {};
};

}  // namespace safepath
