// Four-lane float and int32 vectors (GCC >= 12 and Clang vector extensions). On hosts
// with SIMD they become SSE/NEON instructions; on a Cortex-M without SIMD
// the compiler lowers them to the same scalar operations in lane order, so
// results are bit-identical everywhere (no FMA contraction: -ffp-contract=off).
#pragma once

#include <cstdint>
#include <cstring>

namespace safepath::lanes {

typedef float F4 __attribute__((vector_size(16)));
typedef std::int32_t I4 __attribute__((vector_size(16)));

inline F4 load(const float* p) {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline I4 load(const std::int32_t* p) {
  I4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline I4 max(I4 a, I4 b) { return a > b ? a : b; }
inline I4 min(I4 a, I4 b) { return a < b ? a : b; }
inline std::int32_t horizontal_max(I4 v) {
  const I4 swapped_halves = __builtin_shufflevector(v, v, 2, 3, 0, 1);
  const I4 m = max(v, swapped_halves);
  const I4 swapped_pairs = __builtin_shufflevector(m, m, 1, 0, 3, 2);
  return max(m, swapped_pairs)[0];
}
// (v0 + v2) + (v1 + v3): a fixed order, the same on every target.
inline float horizontal_sum(F4 v) { return (v[0] + v[2]) + (v[1] + v[3]); }
// factor * 2^-shift per lane for shift >= 0, where mantissa_bits holds the
// 23 fraction bits of a factor in [1, 2). Shifts clamp at 126 so a result is
// never denormal (denormal arithmetic is very slow on many CPUs); a clamped
// lane is below 2^-125 and vanishes against the sums it joins, which are >= 1.
inline F4 scaled_pow2_negative(I4 shift, I4 mantissa_bits) {
  const I4 clamped = min(shift, I4{126, 126, 126, 126});
  const I4 bits = ((I4{127, 127, 127, 127} - clamped) << 23) | mantissa_bits;
  F4 result;
  std::memcpy(&result, &bits, sizeof result);
  return result;
}

}  // namespace safepath::lanes
