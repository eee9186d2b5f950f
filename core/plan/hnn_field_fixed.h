// The HNN potential field in fixed point: the same equilibrium and the same
// CDTGSIM sweep as HnnField (hnn_field.h), with integer arithmetic only and
// 6 bytes per cell instead of 8. It is the field for microcontrollers: a
// Cortex-M0+ has no FPU (every float operation would be a library call)
// and a 100 x 100 planner must fit in an STM32F4-class RAM.
//
// x = (mantissa / 2^15) * 2^exponent, mantissa a 16-bit integer in
// [2^15, 2^16) (0 for x = 0), exponent an int32 (no underflow on any map,
// as with ExtFloat). Every rounding truncates, so a computed x_i never
// exceeds the exact (m/A) ws_i sum_j w0_ij x_j of the values it read, which
// is at most b * max_j w0_ij x_j (8 neighbours, w0 <= 1, ws <= 1). A
// neighbour's contribution w0 x_j is truncated to 16 bits too, losing less
// than 2^-15 of it; check_params keeps b <= 1 - 1e-4, so after any
// complete sweep every reached non-target cell still has a neighbour whose
// contribution strictly exceeds its x (README, "No local maxima, and when that holds").
// A cell keeps max(old, new), so values never fall and the neighbour a
// cell was compared against at its update is at least as large later.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/math/elementary.h"
#include "core/plan/ext_float.h"
#include "core/plan/grid.h"
#include "core/plan/hnn_coefficients.h"
#include "core/plan/hnn_params.h"

namespace safepath {

// UnknownCost: the unknown-space weights (HnnParams::ku) with a second
// coefficient half read by each cell's proven bit; off in the firmware
// images, whose tick budget it would pass (firmware_config.h).
template <int W, int H, int MaxSafeDistanceCells, bool UnknownCost = false>
class FixedHnnField {
 public:
  using Shape = GridShape<W, H>;
  using Index = typename Shape::Index;
  // Safety coefficients by squared obstacle distance. With byte distances
  // (compact planners) the table covers every byte value, so the clamp in
  // coefficient_slot compiles away.
  static constexpr std::size_t kCoefficientHalf = coefficient_half(MaxSafeDistanceCells);
  static constexpr std::size_t kCoefficientCount =
      UnknownCost ? coefficient_halves_count(MaxSafeDistanceCells) : coefficient_count(MaxSafeDistanceCells, true);
  static constexpr std::int32_t kZeroExponent = ExtFloat::kZeroExponent;
  static constexpr std::int32_t kZeroThreshold = ExtFloat::kZeroThreshold;

  void set_params(const HnnParams& params) {
    const CoefficientRule rule(params);
    diagonal_ = from_log2(kDiagonalWeightExponent * rule.log2_b());
    input_ = from_log2(math::log2(params.I / params.A));
    for (std::size_t slot = 0; slot < kCoefficientCount; ++slot)
      coefficient_[slot] = from_log2(log2_coefficient_at<UnknownCost, kCoefficientHalf>(rule, slot));
    for (int mask = 0; mask < kDiagonalMaskCount; ++mask) {
      for (int k = 0; k < kDiagonalCount; ++k) {
        const bool legal = (mask & (1 << k)) != 0;
        diagonal_offset_[mask][k] = legal ? diagonal_.exponent : kZeroExponent;
      }
    }
  }

  static constexpr double kExponentRangeBits = kDefaultExponentRangeBits;
  static constexpr bool kUnknownCost = UnknownCost;  // else HnnParams::ku must be 0
  static constexpr bool kSweepsInPairs = false;      // one at a time: a microcontroller has no data cache to spare it
  // Nothing to do when the map changes (PagedHnnField keeps per-cell pages).
  void map_changed(std::int32_t, std::int32_t, std::int32_t, std::int32_t) {}
  void clear() { reset(); }

  void reset(std::size_t columns = Shape::kStride, std::size_t rows = H + 2) {
    for (std::size_t y = 0; y < rows; ++y) {
      const std::size_t row = y * static_cast<std::size_t>(Shape::kStride);
      for (std::size_t i = row; i < row + columns; ++i) {
        mantissa_[i] = 0;
        exponent_[i] = kZeroExponent;
      }
    }
  }

  // One Gauss-Seidel sweep in CDT order (order[0] is the target); with
  // TrackRise returns the largest relative rise (infinity when a cell rose
  // from 0) and keeps max(old, new), else returns 0.
  template <bool TrackRise, typename DistSq>
  float sweep(const Index* order, std::size_t count, const std::uint8_t* flags, const DistSq* dist_sq) {
    if (count == 0) return 0.0f;
    float max_rise = update_target(order[0], flags, dist_sq);
    for (std::size_t q = 1; q < count; ++q) {
      const std::size_t i = order[q];
      const Fixed sum = weighted_sum(i, flags[i]);
      if (sum.mantissa == 0) continue;  // no neighbour reached yet
      const Fixed updated = multiply_nonzero(sum, coefficient_[slot_of(dist_sq[i], flags[i])]);
      // Kept only when higher: truncation can make a recomputed value a
      // unit lower than the one stored, and the ascent argument wants
      // values that never fall.
      const Fixed old{mantissa_[i], exponent_[i]};
      if (!stored_less(old, updated)) continue;
      if (TrackRise)
        max_rise = larger_rise(max_rise, relative_rise(old.mantissa, old.exponent, updated.mantissa, updated.exponent));
      store(i, updated);
    }
    return max_rise;
  }

  ExtFloat potential(std::size_t padded_index) const {
    return to_ext(Fixed{mantissa_[padded_index], exponent_[padded_index]});
  }
  ExtFloat contribution(std::size_t neighbour_index, int direction) const {
    const Fixed x{mantissa_[neighbour_index], exponent_[neighbour_index]};
    return to_ext(direction < kOrthogonalCount ? x : multiply(x, diagonal_));
  }

 private:
  template <typename DistSqValue>
  static std::size_t slot_of(DistSqValue sq, std::uint8_t cell_flags) {
    return compact_coefficient_slot<UnknownCost, kCoefficientHalf, kCoefficientCount>(sq, cell_flags);
  }
  struct Fixed {
    std::uint32_t mantissa;  // [2^15, 2^16), or 0 for zero
    std::int32_t exponent;
  };
  static constexpr std::uint32_t kOne = 1u << 15;
  static constexpr int kDiagonalCount = 4;
  static constexpr int kDiagonalMaskCount = 16;

  // floor(2^fraction * 2^15) with the exponent split off; truncation keeps
  // every weight and coefficient at or below its exact value.
  static Fixed from_log2(double log2_value) {
    const double whole = std::floor(log2_value);
    double scaled = std::floor(math::exp2(log2_value - whole) * kOne);
    Fixed result{static_cast<std::uint32_t>(scaled), static_cast<std::int32_t>(whole)};
    if (result.mantissa >= 2 * kOne) result.mantissa = 2 * kOne - 1;  // rounding at the top of [1, 2)
    if (result.mantissa < kOne) result.mantissa = kOne;
    return result;
  }
  static ExtFloat to_ext(Fixed x) {
    if (x.mantissa == 0) return ExtFloat::zero();
    return ExtFloat{static_cast<float>(x.mantissa) * (1.0f / static_cast<float>(kOne)), x.exponent};
  }
  // Bit index of the leading one of v, for v in [2^26, 2^32).
  static std::uint32_t leading_bit(std::uint32_t v) {
#if defined(__GNUC__) && (!defined(__arm__) || defined(__ARM_FEATURE_CLZ))
    return 31u - static_cast<std::uint32_t>(__builtin_clz(v));
#else
    // ARMv6-M has no CLZ instruction; four compares cover the range.
    return 26u + (v >= (1u << 27)) + (v >= (1u << 28)) + (v >= (1u << 29)) + (v >= (1u << 30)) + (v >= (1u << 31));
#endif
  }
  // v >> shift for shift >= 0, 0 from 32 on. Callers' v is below 2^29, so
  // clamping the shift at 31 gives the same 0; Armv7-M saturates in one
  // instruction (usat), elsewhere a compare does it.
  static std::uint32_t shift_down(std::uint32_t v, std::int32_t shift) {
#if defined(__ARM_FEATURE_SAT)
    return v >> __builtin_arm_usat(shift, 5);
#else
    return shift < 32 ? v >> shift : 0u;
#endif
  }

  // Stored and computed values order by (exponent, mantissa) alone: a zero
  // always carries kZeroExponent, below every non-zero value's exponent.
  static bool stored_less(Fixed a, Fixed b) {
    return a.exponent < b.exponent || (a.exponent == b.exponent && a.mantissa < b.mantissa);
  }

  // a * b, either may be zero.
  static Fixed multiply(Fixed a, Fixed b) {
    if (a.mantissa == 0 || b.mantissa == 0) return Fixed{0, kZeroExponent};
    return multiply_nonzero(a, b);
  }
  // a * b, both non-zero (coefficients always are): the product of the
  // mantissas lies in [2^30, 2^32).
  static Fixed multiply_nonzero(Fixed a, Fixed b) {
    const std::uint32_t p = a.mantissa * b.mantissa;
    const std::int32_t exponent = a.exponent + b.exponent;
    if (p >= (1u << 31)) return Fixed{p >> 16, exponent + 1};
    return Fixed{p >> 15, exponent};
  }
  static Fixed add(Fixed a, Fixed b) {
    if (a.mantissa == 0) return b;
    if (b.mantissa == 0) return a;
    if (a.exponent < b.exponent) {
      const Fixed t = a;
      a = b;
      b = t;
    }
    const std::int32_t gap = a.exponent - b.exponent;
    const std::uint32_t sum = (a.mantissa << 15) + (gap < 32 ? (b.mantissa << 15) >> gap : 0u);
    if (sum >= (1u << 31)) return Fixed{sum >> 16, a.exponent + 1};
    return Fixed{sum >> 15, a.exponent};
  }

  // sum_j w0_ij x_j over the 8 neighbours (illegal diagonals excluded), as
  // a 32-bit sum scaled to the largest weighted exponent seen so far: a
  // larger one shifts the partial sum down first. Each term is below 2^29,
  // so 8 fit 32 bits. One pass with four live values per term suits the
  // few registers of a Cortex-M (a separate max pass spills).
  struct Accumulator {
    std::uint32_t sum;
    std::int32_t top;
    __attribute__((always_inline)) void add(std::uint32_t term, std::int32_t exponent) {
      if (exponent > top) {
        sum = shift_down(sum, exponent - top) + term;
        top = exponent;
      } else {
        sum += shift_down(term, top - exponent);
      }
    }
  };

  __attribute__((always_inline)) Fixed weighted_sum(std::size_t i, std::uint8_t flags) const {
    constexpr std::ptrdiff_t kStride = Shape::kStride;
    const std::int32_t* diagonal_offset = diagonal_offset_[flags >> cell_flag::kDiagonalShift];
    const std::int32_t* e = exponent_ + i;
    const std::uint16_t* m = mantissa_ + i;
    const std::uint32_t wd = diagonal_.mantissa;
    Accumulator acc{static_cast<std::uint32_t>(m[1]) << 12, e[1]};
    acc.add(static_cast<std::uint32_t>(m[-1]) << 12, e[-1]);
    acc.add(static_cast<std::uint32_t>(m[kStride]) << 12, e[kStride]);
    acc.add(static_cast<std::uint32_t>(m[-kStride]) << 12, e[-kStride]);
    // Diagonal directions 4..7: SE, NE, SW, NW (grid.h).
    acc.add((m[kStride + 1] * wd) >> 3, e[kStride + 1] + diagonal_offset[0]);
    acc.add((m[-kStride + 1] * wd) >> 3, e[-kStride + 1] + diagonal_offset[1]);
    acc.add((m[kStride - 1] * wd) >> 3, e[kStride - 1] + diagonal_offset[2]);
    acc.add((m[-kStride - 1] * wd) >> 3, e[-kStride - 1] + diagonal_offset[3]);
    if (acc.top < kZeroThreshold || acc.sum == 0) return Fixed{0, kZeroExponent};
    // sum = (sum_j w0 x_j) * 2^(27 - top), and sum >= 2^27: the term that
    // set the final top went in unshifted. Below 2^32: 8 terms below 2^29.
    const std::uint32_t lead = leading_bit(acc.sum);
    return Fixed{acc.sum >> (lead - 15), acc.top + static_cast<std::int32_t>(lead) - 27};
  }

  // x_T = I/A + (m/A) ws_T sum_j w0_Tj x_j.
  template <typename DistSq>
  float update_target(std::size_t target, const std::uint8_t* flags, const DistSq* dist_sq) {
    const Fixed sum = weighted_sum(target, flags[target]);
    const Fixed updated = add(input_, multiply(sum, coefficient_[slot_of(dist_sq[target], flags[target])]));
    const Fixed old{mantissa_[target], exponent_[target]};
    if (!stored_less(old, updated)) return 0.0f;
    store(target, updated);
    return larger_rise(0.0f, relative_rise(old.mantissa, old.exponent, updated.mantissa, updated.exponent));
  }

  void store(std::size_t i, Fixed x) {
    mantissa_[i] = static_cast<std::uint16_t>(x.mantissa);
    exponent_[i] = x.exponent;
  }

  std::uint16_t mantissa_[Shape::kPaddedCells] = {};
  std::int32_t exponent_[Shape::kPaddedCells] = {};
  Fixed coefficient_[kCoefficientCount] = {};
  std::int32_t diagonal_offset_[kDiagonalMaskCount][kDiagonalCount] = {};
  Fixed diagonal_{kOne, 0};
  Fixed input_{kOne, 0};
};

}  // namespace safepath
