// The HNN's numerical potential field x and its CDT-ordered Gauss-Seidel
// solver (CDTGSIM, paper Section V, steps 2-4).
//
// Equilibrium: A x_i = m * ws_i * sum_j w0_ij x_j (+ I at the target), with
// w0 = 1 orthogonally, b^0.414 diagonally (only without corner cutting),
// ws_i = b^(ks / d_i) when 0 < d_i < Dsafe and 1 otherwise, b = 2md/A.
// x is stored as ExtFloat so it never underflows (DESIGN.md, "Underflow").
//
// Started from x = 0 every sweep only raises x (a sub-solution stays one),
// so after each complete sweep every reached non-target cell has a
// neighbour with a strictly larger weighted output w0_ij * x_j: steepest
// ascent cannot meet a local maximum (DESIGN.md, "No local maxima"). The
// update keeps max(old, new) so that float rounding can never lower x.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/ext_float.h"
#include "core/grid.h"
#include "core/hnn_params.h"

namespace safepath {

template <int W, int H, int MaxSafeDistanceCells>
class HnnField {
 public:
  using Shape = GridShape<W, H>;
  using Index = typename Shape::Index;
  // Safety coefficients are tabulated by squared obstacle distance.
  static constexpr std::size_t kCoefficientCount =
      static_cast<std::size_t>(MaxSafeDistanceCells) * MaxSafeDistanceCells + 1;

  // Builds the per-distance coefficients (m/A) * ws and the diagonal weight.
  // Parameters must already be valid (check_params).
  void set_params(const HnnParams& params) {
    const double log2_b = std::log2(params.decay());
    const double log2_m_over_a = std::log2(params.m / params.A);
    diagonal_weight_ = ExtFloat::from_log2(kDiagonalWeightExponent * log2_b);
    input_ = ExtFloat::from_log2(std::log2(params.I / params.A));
    for (std::size_t sq = 0; sq < kCoefficientCount; ++sq) {
      const double d = std::sqrt(static_cast<double>(sq));
      const bool near = d > 0.0 && d < params.dsafe_cells;
      const double safety_log2 = near ? (params.ks / d) * log2_b : 0.0;
      coefficient_[sq] = ExtFloat::from_log2(log2_m_over_a + safety_log2);
    }
  }

  void reset() {
    for (std::size_t i = 0; i < Shape::kPaddedCells; ++i) {
      mantissa_[i] = 0.0f;
      exponent_[i] = ExtFloat::kZeroExponent;
    }
  }

  // One Gauss-Seidel sweep over `count` cells in CDT order (order[0] is the
  // target). Returns the largest relative rise of x over the sweep (infinity
  // when a cell rose from 0), so callers can test convergence.
  template <typename DistSq>
  float sweep(const Index* order, std::size_t count, const std::uint8_t* flags,
              const DistSq* dist_sq) {
    if (count == 0) return 0.0f;
    float max_rise = update_target(order[0], flags, dist_sq);
    const float diagonal_mantissa = diagonal_weight_.mantissa;
    const std::int32_t diagonal_exponent = diagonal_weight_.exponent;
    for (std::size_t q = 1; q < count; ++q) {
      const std::size_t i = order[q];
      const std::uint8_t cell_flags = flags[i];
      float mant[kNeighbourCount];
      std::int32_t expo[kNeighbourCount];
      for (int k = 0; k < kOrthogonalCount; ++k) {
        const std::size_t j = i + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(Shape::kOffset[k]));
        mant[k] = mantissa_[j];
        expo[k] = exponent_[j];
      }
      for (int k = kOrthogonalCount; k < kNeighbourCount; ++k) {
        const std::size_t j = i + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(Shape::kOffset[k]));
        const bool legal = (cell_flags & cell_flag::diagonal_bit(k)) != 0;
        mant[k] = legal ? mantissa_[j] * diagonal_mantissa : 0.0f;
        expo[k] = legal ? exponent_[j] + diagonal_exponent : ExtFloat::kZeroExponent;
      }
      std::int32_t top = expo[0];
      for (int k = 1; k < kNeighbourCount; ++k) top = expo[k] > top ? expo[k] : top;
      if (top < ExtFloat::kZeroThreshold) continue;  // no neighbour reached yet
      float sum = 0.0f;
      for (int k = 0; k < kNeighbourCount; ++k) {
        sum += mant[k] * pow2_negative(static_cast<std::uint32_t>(top - expo[k]));
      }
      const ExtFloat& coefficient = coefficient_[coefficient_slot(dist_sq[i])];
      const ExtFloat updated = ext_normalise(sum * coefficient.mantissa, top + coefficient.exponent);
      const ExtFloat old{mantissa_[i], exponent_[i]};
      if (ext_less(old, updated)) {
        max_rise = track_rise(max_rise, old, updated);
        mantissa_[i] = updated.mantissa;
        exponent_[i] = updated.exponent;
      }
    }
    return max_rise;
  }

  ExtFloat potential(std::size_t padded_index) const {
    return ExtFloat{mantissa_[padded_index], exponent_[padded_index]};
  }
  // Weighted contribution w0 * x of neighbour `direction` of a cell; the
  // quantity steepest ascent maximises (DESIGN.md, "Which neighbour").
  ExtFloat contribution(std::size_t neighbour_index, int direction) const {
    const ExtFloat x = potential(neighbour_index);
    return direction < kOrthogonalCount ? x : ext_multiply(x, diagonal_weight_);
  }

 private:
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
    const ExtFloat coefficient = coefficient_[coefficient_slot(dist_sq[target])];
    const ExtFloat updated = ext_add(input_, ext_multiply(sum, coefficient));
    const ExtFloat old = potential(target);
    if (!ext_less(old, updated)) return 0.0f;
    mantissa_[target] = updated.mantissa;
    exponent_[target] = updated.exponent;
    return track_rise(0.0f, old, updated);
  }

 private:
  template <typename DistSq>
  static std::size_t coefficient_slot(DistSq sq) {
    return sq < kCoefficientCount ? static_cast<std::size_t>(sq) : kCoefficientCount - 1;
  }

  static float track_rise(float max_rise, ExtFloat old, ExtFloat updated) {
    if (old.is_zero()) return HUGE_VALF;
    const std::int32_t exponent_gap = updated.exponent - old.exponent;
    if (exponent_gap > 1) return HUGE_VALF;
    const float ratio = updated.mantissa / old.mantissa * (exponent_gap == 1 ? 2.0f : 1.0f);
    const float rise = ratio - 1.0f;
    return rise > max_rise ? rise : max_rise;
  }

  float mantissa_[Shape::kPaddedCells] = {};
  std::int32_t exponent_[Shape::kPaddedCells] = {};
  ExtFloat coefficient_[kCoefficientCount] = {};
  ExtFloat diagonal_weight_{};
  ExtFloat input_{};
};

}  // namespace safepath
