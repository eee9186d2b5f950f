#include <cmath>

#include "core/plan/ext_float.h"
#include "tests/support/catch.h"

using safepath::ExtFloat;

TEST_CASE("ExtFloat round-trips log2 values far beyond double range", "[core][ext_float]") {
  for (double l : {0.0, 1.0, -1.0, -0.5, -1234.75, -100000.125, 3.3}) {
    const ExtFloat x = ExtFloat::from_log2(l);
    REQUIRE(x.mantissa >= 1.0f);
    REQUIRE(x.mantissa < 2.0f);
    CHECK(x.log2() == Approx(l).margin(1e-6));
  }
}

TEST_CASE("ExtFloat add and multiply match double arithmetic", "[core][ext_float]") {
  const ExtFloat a = ExtFloat::from_float(3.0f);
  const ExtFloat b = ExtFloat::from_float(0.375f);
  CHECK(std::exp2(safepath::ext_add(a, b).log2()) == Approx(3.375));
  CHECK(std::exp2(safepath::ext_multiply(a, b).log2()) == Approx(1.125));
  CHECK(safepath::ext_less(b, a));
  CHECK_FALSE(safepath::ext_less(a, b));
  CHECK(safepath::ext_less(ExtFloat::zero(), b));
  CHECK(safepath::ext_add(ExtFloat::zero(), b).log2() == Approx(b.log2()));
}
