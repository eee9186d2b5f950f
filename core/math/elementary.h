// The elementary functions the core needs (sin, cos, atan2, exp2, log2,
// hypot), written once for every target.
//
// Why not <cmath>'s: the microcontroller images link newlib's libm, whose
// general-purpose versions cost about 9 KB of flash on the Cortex-M0+
// (pow alone 2.9 KB behind exp2, the Payne-Hanek reduction for huge
// angles 3.3 KB), more than the 64 KiB part can spare. And with one
// implementation on host and target, the decisions the images replay
// match the host's bit for bit by construction, not because two libms
// happen to round alike (the core is built with -ffp-contract=off, so
// no compiler fuses a multiply and an add on one target and not another).
//
// Method: range reduction to a small interval, then a Taylor series long
// enough that its truncation error lies below a unit in the last place;
// every coefficient is an exact rational the compiler rounds once.
// Accuracy: not correctly rounded, but within 2 ulp of the host's libm
// for sin, cos and exp2, 4 for atan2 and log2 (3 measured), and 1 for
// hypot (tests/core/math/test_elementary.cpp). One loop, of a fixed count
// (the polynomials). The bodies are kept out of line (gnu::noinline, which
// GCC and Clang both honour): each is called from a few dozen places, and
// flash, not a call, is what the microcontrollers lack.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace safepath::math {

constexpr double kPi = 3.14159265358979323846;

namespace detail {

inline std::uint64_t bits_of(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
inline double double_of(std::uint64_t b) {
  double v = 0.0;
  std::memcpy(&v, &b, sizeof v);
  return v;
}
// c[0] + z (c[1] + z (c[2] + ...)), n coefficients: one loop instead of
// a chain of calls per term (each a library call on a part without a
// double-precision unit).
[[gnu::noinline]] inline double horner(const double* c, int n, double z) {
  double p = c[n - 1];
  for (int k = n - 2; k >= 0; --k) p = p * z + c[k];
  return p;
}

// 2^n for a normal exponent, -1022 <= n <= 1023.
inline double power_of_two(int n) { return double_of(static_cast<std::uint64_t>(n + 1023) << 52); }

// sin and cos on [-pi/4, pi/4]: the Taylor series to x^15 and x^16; the
// first terms left out are below 5e-17 and 3e-18 there (half an ulp of
// sin and far less of cos).
[[gnu::noinline]] inline double sin_kernel(double x) {
  static constexpr double kOdd[7] = {
      -1.0 / 6.0,        1.0 / 120.0,        -1.0 / 5040.0,         1.0 / 362880.0,
      -1.0 / 39916800.0, 1.0 / 6227020800.0, -1.0 / 1307674368000.0};  // (-1)^k / (2k + 3)!
  const double z = x * x;
  return x + x * z * horner(kOdd, 7, z);
}
[[gnu::noinline]] inline double cos_kernel(double x) {
  static constexpr double kEven[7] = {
      1.0 / 24.0,        -1.0 / 720.0,         1.0 / 40320.0,         -1.0 / 3628800.0,
      1.0 / 479001600.0, -1.0 / 87178291200.0, 1.0 / 20922789888000.0};  // (-1)^k / (2k + 4)!
  const double z = x * x;
  return (1.0 - 0.5 * z) + z * z * horner(kEven, 7, z);
}

// x = n * pi/2 + r with |r| <= pi/4 (a little more after rounding), n mod
// 4 returned. pi/2 in three parts (Cody and Waite): the first two have 33
// significant bits, so n * part is exact for |n| < 2^20, that is for
// |x| < 1.6e6 rad. Beyond (never an angle the robot meets), x is first
// taken modulo 2 pi in plain double arithmetic: finite, less accurate.
struct Reduced {
  double r;
  int quadrant;
};
[[gnu::noinline]] inline Reduced reduce_half_pi(double x) {
  constexpr double kHalfPi1 = 0x1.921fb544p+0;
  constexpr double kHalfPi2 = 0x1.0b4611a6p-34;
  constexpr double kHalfPi3 = 0x1.3198a2e037073p-69;
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kLargest = 1.5e6;
  if (std::fabs(x) > kLargest) x -= 2.0 * kPi * std::floor(x / (2.0 * kPi));
  const double n = std::floor(x * kTwoOverPi + 0.5);
  const double r = ((x - n * kHalfPi1) - n * kHalfPi2) - n * kHalfPi3;
  const long whole = static_cast<long>(n);
  return Reduced{r, static_cast<int>(whole & 3)};
}

// atan on [0, 1]: atan(t) = atan(c) + atan(u), u = (t - c) / (1 + t c),
// with c the nearest of 0, 1/4, 1/2, 3/4, 1 (exact doubles), so |u| <=
// 1/8 and the series to u^19 leaves out less than 1e-19.
[[gnu::noinline]] inline double atan_unit(double t) {
  static constexpr double kCentre[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
  static constexpr double kAtanCentre[5] = {0.0, 0.24497866312686415417, 0.46364760900080611621, 0.64350110879328438680,
                                            0.78539816339744830962};
  const int k = static_cast<int>(std::floor(t * 4.0 + 0.5));
  const int i = k < 0 ? 0 : (k > 4 ? 4 : k);
  const double c = kCentre[i];
  const double u = (t - c) / (1.0 + t * c);
  static constexpr double kOdd[9] = {1.0 / 3.0,   -1.0 / 5.0, 1.0 / 7.0,   -1.0 / 9.0, 1.0 / 11.0,
                                     -1.0 / 13.0, 1.0 / 15.0, -1.0 / 17.0, 1.0 / 19.0};  // (-1)^k / (2k + 3)
  const double z = u * u;
  const double p = horner(kOdd, 9, z);
  return kAtanCentre[i] + (u - u * z * p);
}

}  // namespace detail

// Both of one angle, with one range reduction (a rotation needs both).
struct SinCos {
  double sin;
  double cos;
};
[[gnu::noinline]] inline SinCos sin_cos(double x) {
  if (!std::isfinite(x)) return SinCos{x - x, x - x};
  if (x == 0.0) return SinCos{x, 1.0};
  const detail::Reduced q = detail::reduce_half_pi(x);
  const double s = detail::sin_kernel(q.r), c = detail::cos_kernel(q.r);
  switch (q.quadrant) {
    case 0:
      return SinCos{s, c};
    case 1:
      return SinCos{c, -s};
    case 2:
      return SinCos{-s, -c};
    default:
      return SinCos{-c, s};
  }
}

inline double sin(double x) { return sin_cos(x).sin; }
// cos alone (the follower's, every tick): only the kernel it needs.
[[gnu::noinline]] inline double cos(double x) {
  if (!std::isfinite(x)) return x - x;
  const detail::Reduced q = detail::reduce_half_pi(x);
  switch (q.quadrant) {
    case 0:
      return detail::cos_kernel(q.r);
    case 1:
      return -detail::sin_kernel(q.r);
    case 2:
      return -detail::cos_kernel(q.r);
    default:
      return detail::sin_kernel(q.r);
  }
}

// The angle of (x, y) from the +x axis, in [-pi, pi], as std::atan2
// (signed zeros and infinities aside: atan2(0, 0) is 0).
[[gnu::noinline]] inline double atan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const double ay = std::fabs(y), ax = std::fabs(x);
  if (ay == 0.0 && ax == 0.0) return std::signbit(x) ? (std::signbit(y) ? -kPi : kPi) : y;
  double angle = 0.0;  // in [0, pi/2]: the angle of (ax, ay)
  if (std::isinf(ax) || std::isinf(ay)) {
    angle = std::isinf(ax) ? (std::isinf(ay) ? kPi / 4 : 0.0) : kPi / 2;
  } else if (ay <= ax) {
    angle = detail::atan_unit(ay / ax);
  } else {
    angle = kPi / 2 - detail::atan_unit(ax / ay);
  }
  if (std::signbit(x)) angle = kPi - angle;
  return std::signbit(y) ? -angle : angle;
}

// 2^x: x = n + f with n whole and |f| <= 1/2, 2^f = e^(f ln 2) by its
// series to the 14th power (|f ln 2| <= 0.35: the rest is below 1e-19).
[[gnu::noinline]] inline double exp2(double x) {
  if (std::isnan(x)) return x;
  if (x > 1024.0) return HUGE_VAL;
  if (x < -1080.0) return 0.0;
  const double n = std::floor(x + 0.5);
  const double y = (x - n) * 0.69314718055994530942;
  static constexpr double kInverseFactorial[13] = {
      1.0 / 2.0,         1.0 / 6.0,          1.0 / 24.0,         1.0 / 120.0,     1.0 / 720.0,
      1.0 / 5040.0,      1.0 / 40320.0,      1.0 / 362880.0,     1.0 / 3628800.0, 1.0 / 39916800.0,
      1.0 / 479001600.0, 1.0 / 6227020800.0, 1.0 / 87178291200.0};  // 1 / (k + 2)!
  const double p = detail::horner(kInverseFactorial, 13, y);
  const double fraction = 1.0 + (y + y * y * p);
  int whole = static_cast<int>(n);
  // 2^whole in at most two normal factors (a subnormal or an infinite
  // result still rounds once, in the last product).
  double result = fraction;
  if (whole > 1023) {
    result *= detail::power_of_two(1023);
    whole -= 1023;
  } else if (whole < -1022) {
    result *= detail::power_of_two(-1022);
    whole += 1022;
  }
  if (whole < -1022) whole = -1022;
  return result * detail::power_of_two(whole);
}

// log2(x): x = m 2^e with sqrt(1/2) <= m < sqrt(2), ln m = 2 atanh(s) with
// s = (m - 1) / (m + 1), |s| <= 0.172: the series to s^21 leaves out less
// than 1e-19.
[[gnu::noinline]] inline double log2(double x) {
  if (std::isnan(x) || x < 0.0) return (x - x) / (x - x);  // NaN
  if (x == 0.0) return -HUGE_VAL;
  if (std::isinf(x)) return x;
  int exponent_bias = 0;
  if (x < 0x1p-1022) {  // subnormal: scale into the normal range first
    x *= 0x1p54;
    exponent_bias = -54;
  }
  const std::uint64_t b = detail::bits_of(x);
  int e = static_cast<int>((b >> 52) & 0x7FF) - 1023;
  double m = detail::double_of((b & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1023} << 52));  // [1, 2)
  if (m > 1.41421356237309504880) {
    m *= 0.5;
    e += 1;
  }
  const double s = (m - 1.0) / (m + 1.0);
  const double z = s * s;
  static constexpr double kOdd[10] = {1.0 / 3.0,  1.0 / 5.0,  1.0 / 7.0,  1.0 / 9.0,  1.0 / 11.0,
                                      1.0 / 13.0, 1.0 / 15.0, 1.0 / 17.0, 1.0 / 19.0, 1.0 / 21.0};  // 1 / (2k + 3)
  const double p = detail::horner(kOdd, 10, z);
  const double ln_m = 2.0 * (s + s * z * p);
  return static_cast<double>(e + exponent_bias) + ln_m * 1.44269504088896340736;
}

// sqrt(x^2 + y^2), for the lengths the robot measures (metres and
// millimetres: no intermediate overflow to guard against).
inline double hypot(double x, double y) { return std::sqrt(x * x + y * y); }

}  // namespace safepath::math
