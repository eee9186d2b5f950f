// Extended-range positive number: value = mantissa * 2^exponent with a float
// mantissa in [1, 2) and a 32-bit exponent.
//
// Why: the HNN potential decays by a constant factor per cell (about 2^5 per
// cell at A = 32), so float or double underflow to exactly 0 within a few
// hundred cells and the robot loses its gradient (README, "Underflow").
// Keeping the exponent as an integer makes the potential exact to float
// precision at any distance, and the Gauss-Seidel update needs only shifts,
// multiplies and adds, no exp/log per neighbour.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/math/elementary.h"

namespace safepath {

struct ExtFloat {
  // Exponent of zero: far below any reachable value, so a max over exponents
  // never picks a zero and shifts against it flush to 0.
  static constexpr std::int32_t kZeroExponent = -(1 << 29);
  // Any exponent below this is treated as zero (leaves room for offsets).
  static constexpr std::int32_t kZeroThreshold = -(1 << 28);

  float mantissa = 0.0f;  // [1, 2), or 0 for zero
  std::int32_t exponent = kZeroExponent;

  static constexpr ExtFloat zero() { return ExtFloat{}; }
  constexpr bool is_zero() const { return mantissa == 0.0f; }

  // 2^log2_value.
  static ExtFloat from_log2(double log2_value) {
    const double floor_value = std::floor(log2_value);
    ExtFloat result;
    result.exponent = static_cast<std::int32_t>(floor_value);
    result.mantissa = static_cast<float>(math::exp2(log2_value - floor_value));
    if (result.mantissa >= 2.0f) {  // rounding at the top of [1, 2)
      result.mantissa = 1.0f;
      result.exponent += 1;
    }
    return result;
  }

  // A positive, finite, normal float (0 maps to zero).
  static ExtFloat from_float(float value) {
    if (!(value > 0.0f)) return zero();
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    ExtFloat result;
    result.exponent = static_cast<std::int32_t>((bits >> 23) & 0xFFu) - 127;
    bits = (bits & 0x007FFFFFu) | (127u << 23);
    std::memcpy(&result.mantissa, &bits, sizeof bits);
    return result;
  }

  // log2 of the value; -infinity for zero.
  double log2() const {
    if (is_zero()) return -HUGE_VAL;
    return static_cast<double>(exponent) + math::log2(static_cast<double>(mantissa));
  }
};

// 2^-shift for shift in [0, 126]; 0 for larger shifts (below float range,
// and far below float precision relative to the leading term).
inline float pow2_negative(std::uint32_t shift) {
  const std::uint32_t bits = shift <= 126u ? (127u - shift) << 23 : 0u;
  float result;
  std::memcpy(&result, &bits, sizeof result);
  return result;
}

// Normalise r * 2^exponent for r a positive normal float (no zero check:
// the sweep's sums are >= 1 by construction).
inline ExtFloat ext_normalise_positive(float r, std::int32_t exponent) {
  std::uint32_t bits;
  std::memcpy(&bits, &r, sizeof bits);
  ExtFloat result;
  result.exponent = exponent + static_cast<std::int32_t>(bits >> 23) - 127;
  bits = (bits & 0x007FFFFFu) | (127u << 23);
  std::memcpy(&result.mantissa, &bits, sizeof bits);
  return result;
}

// Normalise r * 2^exponent with r a positive normal float.
inline ExtFloat ext_normalise(float r, std::int32_t exponent) {
  ExtFloat result = ExtFloat::from_float(r);
  result.exponent += exponent;
  return result;
}

inline ExtFloat ext_multiply(ExtFloat a, ExtFloat b) {
  if (a.is_zero() || b.is_zero()) return ExtFloat::zero();
  return ext_normalise(a.mantissa * b.mantissa, a.exponent + b.exponent);
}

inline ExtFloat ext_add(ExtFloat a, ExtFloat b) {
  if (a.is_zero()) return b;
  if (b.is_zero()) return a;
  if (a.exponent < b.exponent) {
    const ExtFloat t = a;
    a = b;
    b = t;
  }
  const std::uint32_t shift = static_cast<std::uint32_t>(a.exponent - b.exponent);
  return ext_normalise(a.mantissa + b.mantissa * pow2_negative(shift), a.exponent);
}

// a < b for normalised values.
constexpr bool ext_less(ExtFloat a, ExtFloat b) {
  if (a.is_zero()) return !b.is_zero();
  if (b.is_zero()) return false;
  return a.exponent < b.exponent || (a.exponent == b.exponent && a.mantissa < b.mantissa);
}

}  // namespace safepath
