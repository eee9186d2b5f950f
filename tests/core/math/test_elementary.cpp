// The core's own elementary functions against the host's libm: within a
// few ulp over the ranges the robot uses and well beyond, and the special
// values handled as <cmath> does.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "core/math/elementary.h"
#include "tests/support/catch.h"

namespace {

// Distance in units of the last place of `expected`, with an absolute
// floor for results near zero (sin near a multiple of pi: the reduction's
// absolute error, not a relative one, is what can be promised there).
double ulp_error(double got, double expected, double absolute_floor = 0.0) {
  const double ulp = std::nextafter(std::fabs(expected), HUGE_VAL) - std::fabs(expected);
  const double unit = ulp > absolute_floor ? ulp : absolute_floor;
  return std::fabs(got - expected) / unit;
}

constexpr double kTiny = 0x1p-60;  // 8.7e-19: the floor near the zeros of sin and cos

}  // namespace

TEST_CASE("sin and cos are within 2 ulp of libm from -1e6 to 1e6 rad", "[math]") {
  std::mt19937_64 rng(7);
  double worst_sin = 0.0, worst_cos = 0.0;
  for (const double span : {0.7, 3.5, 10.0, 1000.0, 1.0e6}) {
    std::uniform_real_distribution<double> angle(-span, span);
    for (int k = 0; k < 100000; ++k) {
      const double x = angle(rng);
      const double es = ulp_error(safepath::math::sin(x), std::sin(x), kTiny * (1.0 + std::fabs(x)));
      const double ec = ulp_error(safepath::math::cos(x), std::cos(x), kTiny * (1.0 + std::fabs(x)));
      worst_sin = es > worst_sin ? es : worst_sin;
      worst_cos = ec > worst_cos ? ec : worst_cos;
    }
  }
  INFO("worst sin " << worst_sin << " ulp, worst cos " << worst_cos << " ulp");
  CHECK(worst_sin <= 2.0);
  CHECK(worst_cos <= 2.0);
}

TEST_CASE("sin and cos: exact points, symmetry and special values", "[math]") {
  using safepath::math::cos;
  using safepath::math::sin;
  CHECK(sin(0.0) == 0.0);
  CHECK(cos(0.0) == 1.0);
  CHECK(std::signbit(sin(-0.0)));
  CHECK(sin(1e-300) == 1e-300);
  for (const double x : {0.1, 0.5, 0.785, 1.0, 2.0, 3.0, 100.0}) {
    CHECK(sin(-x) == -sin(x));
    CHECK(cos(-x) == cos(x));
  }
  CHECK(std::fabs(sin(safepath::math::kPi)) < 1e-15);
  CHECK(std::fabs(cos(safepath::math::kPi / 2)) < 1e-15);
  CHECK(std::isnan(sin(HUGE_VAL)));
  CHECK(std::isnan(cos(-HUGE_VAL)));
  CHECK(std::isnan(sin(std::numeric_limits<double>::quiet_NaN())));
  // Beyond the three-part reduction: finite and bounded, not accurate.
  for (const double x : {2.0e6, -3.7e9, 1.0e300}) {
    CHECK(std::fabs(sin(x)) <= 1.0);
    CHECK(std::fabs(cos(x)) <= 1.0);
  }
}

TEST_CASE("atan2 is within 4 ulp of libm in every quadrant", "[math]") {
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (const double scale : {1e-3, 1.0, 1e4}) {
    std::uniform_real_distribution<double> coordinate(-scale, scale);
    for (int k = 0; k < 200000; ++k) {
      const double y = coordinate(rng), x = coordinate(rng);
      const double e = ulp_error(safepath::math::atan2(y, x), std::atan2(y, x));
      worst = e > worst ? e : worst;
    }
  }
  INFO("worst atan2 " << worst << " ulp");
  CHECK(worst <= 4.0);
}

TEST_CASE("atan2: axes, diagonals and special values", "[math]") {
  using safepath::math::atan2;
  using safepath::math::kPi;
  CHECK(atan2(0.0, 1.0) == 0.0);
  CHECK(atan2(1.0, 0.0) == kPi / 2);
  CHECK(atan2(-1.0, 0.0) == -kPi / 2);
  CHECK(atan2(0.0, -1.0) == kPi);
  CHECK(atan2(-0.0, -1.0) == -kPi);
  CHECK(atan2(1.0, 1.0) == kPi / 4);
  CHECK(atan2(0.0, 0.0) == 0.0);
  CHECK(atan2(1.0, HUGE_VAL) == 0.0);
  CHECK(atan2(HUGE_VAL, 1.0) == kPi / 2);
  CHECK(atan2(HUGE_VAL, HUGE_VAL) == kPi / 4);
  CHECK(std::isnan(atan2(std::numeric_limits<double>::quiet_NaN(), 1.0)));
  for (const double t : {0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0, 2.0, 10.0}) {
    CHECK(atan2(t, 1.0) == -atan2(-t, 1.0));
  }
}

TEST_CASE("exp2 within 2 ulp and log2 within 4 ulp of libm, both exact on powers of two", "[math]") {
  std::mt19937_64 rng(13);
  double worst_exp = 0.0, worst_log = 0.0;
  std::uniform_real_distribution<double> exponent(-1070.0, 1023.0);
  std::uniform_real_distribution<double> small(-2.0, 2.0);
  for (int k = 0; k < 200000; ++k) {
    const double x = k % 2 ? exponent(rng) : small(rng);
    // Subnormal results have fewer bits: compare against the smallest normal's ulp.
    const double e = ulp_error(safepath::math::exp2(x), std::exp2(x), 0x1p-1074);
    worst_exp = e > worst_exp ? e : worst_exp;
    const double v = std::exp2(x);
    if (v > 0.0 && std::isfinite(v)) {
      const double l = ulp_error(safepath::math::log2(v), std::log2(v), 0x1p-60);
      worst_log = l > worst_log ? l : worst_log;
    }
  }
  INFO("worst exp2 " << worst_exp << " ulp, worst log2 " << worst_log << " ulp");
  CHECK(worst_exp <= 2.0);
  CHECK(worst_log <= 4.0);
  for (int n = -1074; n <= 1023; ++n) {
    const double p = std::ldexp(1.0, n);
    CHECK(safepath::math::log2(p) == static_cast<double>(n));
    if (n >= -1022) CHECK(safepath::math::exp2(static_cast<double>(n)) == p);
  }
}

TEST_CASE("exp2 and log2: special values", "[math]") {
  using safepath::math::exp2;
  using safepath::math::log2;
  CHECK(exp2(0.0) == 1.0);
  CHECK(exp2(2000.0) == HUGE_VAL);
  CHECK(exp2(-2000.0) == 0.0);
  CHECK(exp2(-1074.0) == 0x1p-1074);
  CHECK(std::isnan(exp2(std::numeric_limits<double>::quiet_NaN())));
  CHECK(log2(1.0) == 0.0);
  CHECK(log2(0.0) == -HUGE_VAL);
  CHECK(log2(HUGE_VAL) == HUGE_VAL);
  CHECK(std::isnan(log2(-1.0)));
  CHECK(std::isnan(log2(std::numeric_limits<double>::quiet_NaN())));
}

TEST_CASE("hypot is within an ulp of libm for the robot's lengths", "[math]") {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> length(-20000.0, 20000.0);
  double worst = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const double x = length(rng), y = length(rng);
    const double e = ulp_error(safepath::math::hypot(x, y), std::hypot(x, y));
    worst = e > worst ? e : worst;
  }
  INFO("worst hypot " << worst << " ulp");
  CHECK(worst <= 1.0);
  CHECK(safepath::math::hypot(3.0, 4.0) == 5.0);
  CHECK(safepath::math::hypot(0.0, 0.0) == 0.0);
}

TEST_CASE("sin_cos gives sin and cos bit for bit", "[math]") {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> angle(-20.0, 20.0);
  for (int k = 0; k < 20000; ++k) {
    const double x = k < 4 ? (k < 2 ? 0.0 : -0.0) + (k % 2 ? safepath::math::kPi : 0.0) : angle(rng);
    const safepath::math::SinCos both = safepath::math::sin_cos(x);
    REQUIRE(both.sin == safepath::math::sin(x));
    REQUIRE(both.cos == safepath::math::cos(x));
  }
  CHECK(std::signbit(safepath::math::sin_cos(-0.0).sin));
  CHECK(std::isnan(safepath::math::sin_cos(HUGE_VAL).cos));
}
