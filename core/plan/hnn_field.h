// The HNN's numerical potential field x and its CDT-ordered Gauss-Seidel
// solver (CDTGSIM, paper Section V, steps 2-4).
//
// Equilibrium: A x_i = m * ws_i * sum_j w0_ij x_j (+ I at the target), with
// w0 = 1 orthogonally, b^0.414 diagonally (only without corner cutting),
// ws_i = b^(ks / d_i) when 0 < d_i < Dsafe and 1 otherwise, b = 2md/A.
// x is stored as ExtFloat so it never underflows (README, "Underflow").
//
// Started from x = 0 every sweep only raises x (a sub-solution stays one),
// so after each complete sweep every reached non-target cell has a
// neighbour with a strictly larger weighted output w0_ij * x_j: steepest
// ascent cannot meet a local maximum (README, "No local maxima, and when that holds"). In
// float an update can come out a few ulps (about 1e-6 relative) below the
// exact value; the margin b <= 1 - 1e-4 that check_params enforces absorbs
// that, so x_i < max_j w0_ij x_j holds all the same. (The convergence
// sweeps, which measure each rise, keep max(old, new).)
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/math/elementary.h"
#include "core/plan/ext_float.h"
#include "core/plan/grid.h"
#include "core/plan/hnn_coefficients.h"
#include "core/plan/hnn_params.h"
#include "core/plan/host_clones.h"
#include "core/plan/lanes.h"

namespace safepath {

template <int W, int H, int MaxSafeDistanceCells>
class HnnField {
 public:
  using Shape = GridShape<W, H>;
  using Index = typename Shape::Index;
  // Coefficients are tabulated by squared obstacle distance, in two halves
  // (cells not proven, proven: CoefficientRule).
  static constexpr std::size_t kCoefficientHalf = coefficient_half(MaxSafeDistanceCells);
  static constexpr std::size_t kCoefficientCount = coefficient_halves_count(MaxSafeDistanceCells);

  // Builds the per-distance coefficients (m/A) * ws and the diagonal weight.
  // Parameters must already be valid (check_params).
  void set_params(const HnnParams& params) {
    const CoefficientRule rule(params);
    diagonal_weight_ = ExtFloat::from_log2(kDiagonalWeightExponent * rule.log2_b());
    build_row_lanes();
    input_ = ExtFloat::from_log2(math::log2(params.I / params.A));
    for (std::size_t slot = 0; slot < kCoefficientCount; ++slot)
      coefficient_[slot] = ExtFloat::from_log2(log2_coefficient_at<true, kCoefficientHalf>(rule, slot));
  }

  static constexpr double kExponentRangeBits = kDefaultExponentRangeBits;
  static constexpr bool kUnknownCost = true;  // HnnParams::ku is honoured
  // Budgeted sweeps may run two at a time (sweep_pair): a host's caches.
  static constexpr bool kSweepsInPairs = true;
  // Nothing to do when the map changes (PagedHnnField keeps per-cell pages).
  void map_changed(std::int32_t, std::int32_t, std::int32_t, std::int32_t) {}
  void clear() { reset(); }

  // x = 0 on the top-left `columns` x `rows` of the padded grid (cells
  // beyond a smaller map are never written, so they stay 0).
  void reset(std::size_t columns = Shape::kStride, std::size_t rows = H + 2) {
    for (std::size_t y = 0; y < rows; ++y) {
      const std::size_t row = y * static_cast<std::size_t>(Shape::kStride);
      for (std::size_t i = row; i < row + columns; ++i) {
        mantissa_[i] = 0.0f;
        exponent_[i] = ExtFloat::kZeroExponent;
      }
    }
  }

  // One Gauss-Seidel sweep over `count` cells in CDT order (order[0] is the
  // target). With TrackRise, returns the largest relative rise of x over the
  // sweep (infinity when a cell rose from 0) so callers can test
  // convergence; without, returns 0 and skips that work.
  template <bool TrackRise, typename DistSq>
  SAFEPATH_HOT_LOOP float sweep(const Index* order, std::size_t count, const std::uint8_t* flags,
                                const DistSq* dist_sq) {
    if (count == 0) return 0.0f;
    float max_rise = update_target(order[0], flags, dist_sq);
    const bool prefetch = kPrefetch && count >= kPrefetchFromCells;
    for (std::size_t q = 1; q < count; ++q) {
      if (prefetch && q + kPrefetchAhead < count) prefetch_cell(order[q + kPrefetchAhead], flags, dist_sq);
      max_rise = update_cell<TrackRise>(order[q], flags, dist_sq, max_rise);
    }
    return max_rise;
  }

  // Two sweeps in one pass, with the same result bit for bit: the second
  // runs `lag` places behind the first. With lag >= 3 * the order's largest
  // class (ConstrainedDistance::largest_class), the cell the second sweep
  // updates lies at least 3 classes below the one the first sweep updates
  // in the same step. A cell reads only neighbours within 2 classes of its
  // own (orthogonal ones within 1; a legal diagonal has both side cells
  // free, so within 2), so each update reads exactly the values it reads
  // when the sweeps run one after the other: the first sweep's cell, none
  // the second has touched; the second's, every cell of up to 2 classes
  // above it already swept once. What it saves is memory traffic: the
  // second sweep reads the rows the first brought into the caches a few
  // classes ago (on a 1024 x 1024 map the sweeps' time fell by about a
  // quarter, on 512 x 512 maps by 0 to 7%).
  template <typename DistSq>
  SAFEPATH_HOT_LOOP void sweep_pair(const Index* order, std::size_t count, const std::uint8_t* flags,
                                    const DistSq* dist_sq, std::size_t lag) {
    if (count == 0) return;
    if (lag < 1) lag = 1;
    (void)update_target(order[0], flags, dist_sq);
    const bool prefetch = kPrefetch && count >= kPrefetchFromCells;
    const std::size_t steps = count + lag;
    for (std::size_t q = 1; q < steps; ++q) {
      if (q < count) {
        if (prefetch && q + kPrefetchAhead < count) prefetch_cell(order[q + kPrefetchAhead], flags, dist_sq);
        (void)update_cell<false>(order[q], flags, dist_sq, 0.0f);
      }
      if (q >= lag) {
        const std::size_t behind = q - lag;
        if (behind == 0) {
          (void)update_target(order[0], flags, dist_sq);
        } else {
          (void)update_cell<false>(order[behind], flags, dist_sq, 0.0f);
        }
      }
    }
  }

  ExtFloat potential(std::size_t padded_index) const {
    return ExtFloat{mantissa_[padded_index], exponent_[padded_index]};
  }
  // Weighted contribution w0 * x of neighbour `direction` of a cell; the
  // quantity steepest ascent maximises (README, "Which neighbour to climb to").
  ExtFloat contribution(std::size_t neighbour_index, int direction) const {
    const ExtFloat x = potential(neighbour_index);
    return direction < kOrthogonalCount ? x : ext_multiply(x, diagonal_weight_);
  }

 private:
  // When the swept cells outgrow a host's L2 cache (64k cells and more,
  // about 1 MB of field, flags, distances and order) the sweep waits on
  // memory, because the BFS order walks a wavefront across every row; the
  // rows a cell kPrefetchAhead places later reads, and its flags and
  // distance, are requested early. Measured on 512 x 512 and 1024 x 1024
  // maps (README, "The planner"); smaller sweeps stay in the caches and
  // skip it (as does every grid too small to hold that many cells).
  static constexpr std::size_t kPrefetchFromCells = std::size_t{1} << 16;
  static constexpr bool kPrefetch = Shape::kPaddedCells >= kPrefetchFromCells;
  static constexpr std::size_t kPrefetchAhead = 32;
  struct RowLanes {
    lanes::I4 above_offset;  // w0 exponent, or "zero" for illegal and unused lanes
    lanes::I4 below_offset;
    lanes::I4 above_fraction;  // fraction bits of w0's mantissa (0 orthogonally)
    lanes::I4 below_fraction;
  };
  static constexpr int kDiagonalMaskCount = 16;

  // The rows a later update of cell i reads, and its flags and distance.
  template <typename DistSq>
  SAFEPATH_HOT_HELPER void prefetch_cell(std::size_t i, const std::uint8_t* flags, const DistSq* dist_sq) const {
    constexpr std::size_t kStride = static_cast<std::size_t>(Shape::kStride);
    __builtin_prefetch(mantissa_ + i - kStride - 1);
    __builtin_prefetch(exponent_ + i - kStride - 1);
    __builtin_prefetch(mantissa_ + i - 1);
    __builtin_prefetch(exponent_ + i - 1);
    __builtin_prefetch(mantissa_ + i + kStride - 1);
    __builtin_prefetch(exponent_ + i + kStride - 1);
    __builtin_prefetch(flags + i);
    __builtin_prefetch(dist_sq + i);
  }

  // One cell's update (not the target's). Three rows of four lanes: (x-1,
  // x, x+1, x+2) above, level, below. Per-lane exponent offsets and weight
  // fraction bits carry w0; the corner-cutting rule and unused lanes push
  // the exponent to "zero". With TrackRise the cell keeps max(old, new) and
  // the largest rise so far is returned.
  template <bool TrackRise, typename DistSq>
  SAFEPATH_HOT_HELPER float update_cell(std::size_t i, const std::uint8_t* flags, const DistSq* dist_sq,
                                        float max_rise) {
    constexpr std::size_t kStride = static_cast<std::size_t>(Shape::kStride);
    const lanes::I4 middle_offset = {0, ExtFloat::kZeroExponent, 0, ExtFloat::kZeroExponent};
    const lanes::I4 no_fraction = {0, 0, 0, 0};
    const std::uint8_t cell_flags = flags[i];
    const RowLanes& rows = row_lanes_[cell_flags >> cell_flag::kDiagonalShift];
    const std::size_t above = i - kStride - 1;
    const std::size_t level = i - 1;
    const std::size_t below = i + kStride - 1;
    const lanes::I4 e_above = lanes::load(exponent_ + above) + rows.above_offset;
    const lanes::I4 e_level = lanes::load(exponent_ + level) + middle_offset;
    const lanes::I4 e_below = lanes::load(exponent_ + below) + rows.below_offset;
    const std::int32_t top = lanes::horizontal_max(lanes::max(lanes::max(e_above, e_level), e_below));
    if (top < ExtFloat::kZeroThreshold) return max_rise;  // no neighbour reached yet
    const lanes::I4 top4 = {top, top, top, top};
    const lanes::F4 terms =
        lanes::load(mantissa_ + above) * lanes::scaled_pow2_negative(top4 - e_above, rows.above_fraction) +
        lanes::load(mantissa_ + level) * lanes::scaled_pow2_negative(top4 - e_level, no_fraction) +
        lanes::load(mantissa_ + below) * lanes::scaled_pow2_negative(top4 - e_below, rows.below_fraction);
    const float sum = lanes::horizontal_sum(terms);
    const ExtFloat& coefficient = coefficient_[coefficient_slot<kCoefficientHalf>(dist_sq[i], cell_flags)];
    const ExtFloat updated = ext_normalise_positive(sum * coefficient.mantissa, top + coefficient.exponent);
    if (TrackRise) {
      const ExtFloat old{mantissa_[i], exponent_[i]};
      if (!ext_less(old, updated)) return max_rise;
      max_rise = larger_rise(max_rise, relative_rise(old.mantissa, old.exponent, updated.mantissa, updated.exponent));
    }
    mantissa_[i] = updated.mantissa;
    exponent_[i] = updated.exponent;
    return max_rise;
  }

  // Lane j of the row above is neighbour (x - 1 + j, y - 1): NW (7), N (3),
  // NE (5), unused; below: SW (6), S (2), SE (4), unused.
  void build_row_lanes() {
    std::uint32_t wd_bits;
    std::memcpy(&wd_bits, &diagonal_weight_.mantissa, sizeof wd_bits);
    const std::int32_t fd = static_cast<std::int32_t>(wd_bits & 0x007FFFFFu);
    const std::int32_t ed = diagonal_weight_.exponent;
    constexpr std::int32_t kOff = ExtFloat::kZeroExponent;
    for (int mask = 0; mask < kDiagonalMaskCount; ++mask) {
      const auto bit = [mask](int direction) { return (mask & (1 << (direction - kOrthogonalCount))) != 0; };
      RowLanes& r = row_lanes_[mask];
      r.above_fraction = lanes::I4{fd, 0, fd, 0};
      r.below_fraction = lanes::I4{fd, 0, fd, 0};
      r.above_offset = lanes::I4{bit(7) ? ed : kOff, 0, bit(5) ? ed : kOff, kOff};
      r.below_offset = lanes::I4{bit(6) ? ed : kOff, 0, bit(4) ? ed : kOff, kOff};
    }
  }

  // x_T = I/A + (m/A) ws_T sum_j w0_Tj x_j.
  template <typename DistSq>
  float update_target(std::size_t target, const std::uint8_t* flags, const DistSq* dist_sq) {
    ExtFloat sum = ExtFloat::zero();
    for (int k = 0; k < kNeighbourCount; ++k) {
      const bool legal = k < kOrthogonalCount || (flags[target] & cell_flag::diagonal_bit(k)) != 0;
      if (!legal) continue;
      const std::size_t j = target + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(Shape::kOffset[k]));
      sum = ext_add(sum, contribution(j, k));
    }
    const ExtFloat coefficient = coefficient_[coefficient_slot<kCoefficientHalf>(dist_sq[target], flags[target])];
    const ExtFloat updated = ext_add(input_, ext_multiply(sum, coefficient));
    const ExtFloat old = potential(target);
    if (!ext_less(old, updated)) return 0.0f;
    mantissa_[target] = updated.mantissa;
    exponent_[target] = updated.exponent;
    return larger_rise(0.0f, relative_rise(old.mantissa, old.exponent, updated.mantissa, updated.exponent));
  }

 private:
  // One slack element: the last lane of the bottom-right cell's row below
  // reads one past the padded grid (with weight 0).
  float mantissa_[Shape::kPaddedCells + 1] = {};
  std::int32_t exponent_[Shape::kPaddedCells + 1] = {};
  RowLanes row_lanes_[kDiagonalMaskCount] = {};
  ExtFloat coefficient_[kCoefficientCount] = {};
  ExtFloat diagonal_weight_{};
  ExtFloat input_{};
};

}  // namespace safepath
