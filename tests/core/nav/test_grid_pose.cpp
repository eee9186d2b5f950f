// Angles and frames of the map pose.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "core/nav/grid_pose.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {
bool same_bits(double a, double b) {
  std::uint64_t x = 0, y = 0;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}
}  // namespace

TEST_CASE("wrap_angle is std::remainder bit for bit within three half-turns", "[nav][pose]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> within(-3.0 * kPiValue, 3.0 * kPiValue);
  int differing = 0;
  for (int k = 0; k < 200000; ++k) {
    const double a = within(rng);
    if (!same_bits(wrap_angle(a), std::remainder(a, 2.0 * kPiValue))) ++differing;
  }
  CHECK(differing == 0);
  // At whole turns the zero's sign may differ (-2 pi + 2 pi is +0): equal values.
  for (const double a : {0.0, kPiValue, -kPiValue, 2.0 * kPiValue, -2.0 * kPiValue, 1e-300, -1e-300}) {
    CHECK(wrap_angle(a) == std::remainder(a, 2.0 * kPiValue));
  }
}

TEST_CASE("wrap_angle keeps far angles in range and close to the exact remainder", "[nav][pose]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> far(-2000.0, 2000.0);
  for (int k = 0; k < 20000; ++k) {
    const double a = far(rng);
    const double w = wrap_angle(a);
    REQUIRE(w >= -kPiValue);
    REQUIRE(w <= kPiValue);
    const double exact = std::remainder(a, 2.0 * kPiValue);
    // Near +-pi the two may pick opposite ends of the same angle.
    CHECK(std::fabs(std::remainder(w - exact, 2.0 * kPiValue)) < 1e-12);
  }
  CHECK(std::isnan(wrap_angle(NAN)));
}
