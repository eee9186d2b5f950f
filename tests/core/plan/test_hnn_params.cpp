#include <algorithm>
#include <cmath>
#include <string>

#include "core/plan/hnn_params.h"
#include "core/plan/planner.h"
#include "tests/support/catch.h"

using namespace safepath;

namespace {
ParamCheck check(const HnnParams& p) { return check_params(p, 32.0, 1e4); }
}  // namespace

TEST_CASE("Default parameters are A=32 m=1 I=1 ks=5 Dsafe=5 and valid", "[core][params]") {
  const HnnParams p;
  CHECK(p.A == 32.0);
  CHECK(p.m == 1.0);
  CHECK(p.I == 1.0);
  CHECK(p.ks == 5.0);
  CHECK(p.dsafe_cells == 5.0);
  CHECK(check(p) == ParamCheck::ok);
  CHECK(p.decay() == Approx(0.25));
}

TEST_CASE("The paper's A=8, m=1 sits on the boundary A = 2md and is refused with a reason", "[core][params]") {
  HnnParams p;
  p.A = 8.0;
  p.m = 1.0;
  REQUIRE(check(p) == ParamCheck::a_not_above_2md);
  const std::string message = to_message(ParamCheck::a_not_above_2md);
  CHECK(message.find("strictly greater than 2*m*d") != std::string::npos);
  CHECK(message.find("A = 8, m = 1") != std::string::npos);
  p.A = 7.0;
  CHECK(check(p) == ParamCheck::a_not_above_2md);
  p.A = 8.0 * 1.00001;
  CHECK(check(p) == ParamCheck::a_too_close_to_2md);
  p.A = 8.1;
  CHECK(check(p) == ParamCheck::ok);
}

TEST_CASE("Each parameter rule names the rule that failed", "[core][params]") {
  const auto with = [](auto edit) {
    HnnParams p;
    edit(p);
    return check(p);
  };
  CHECK(with([](HnnParams& p) { p.m = 0; }) == ParamCheck::m_not_positive);
  CHECK(with([](HnnParams& p) { p.m = -1; }) == ParamCheck::m_not_positive);
  CHECK(with([](HnnParams& p) { p.I = 0; }) == ParamCheck::i_not_positive);
  CHECK(with([](HnnParams& p) { p.ks = -0.1; }) == ParamCheck::ks_negative);
  CHECK(with([](HnnParams& p) { p.ks = 0; }) == ParamCheck::ok);
  CHECK(with([](HnnParams& p) { p.dsafe_cells = -1; }) == ParamCheck::dsafe_negative);
  CHECK(with([](HnnParams& p) { p.dsafe_cells = 0; }) == ParamCheck::ok);
  CHECK(with([](HnnParams& p) { p.dsafe_cells = 33; }) == ParamCheck::dsafe_above_capacity);
  CHECK(with([](HnnParams& p) { p.robot_radius_cells = -1; }) == ParamCheck::radius_negative);
  CHECK(with([](HnnParams& p) { p.A = std::nan(""); }) == ParamCheck::not_finite);
  CHECK(with([](HnnParams& p) { p.ku = -0.5; }) == ParamCheck::ku_negative);
  CHECK(with([](HnnParams& p) { p.ku = HUGE_VAL; }) == ParamCheck::not_finite);
  CHECK(with([](HnnParams& p) { p.ku = 3.0; }) == ParamCheck::ok);
  CHECK(with([](HnnParams& p) { p.ku = 1e9; }) == ParamCheck::decay_too_steep);
  CHECK(with([](HnnParams& p) { p.ks = 1e9; }) == ParamCheck::decay_too_steep);
  CHECK(with([](HnnParams& p) { p.keepout_radius_cells = -1; }) == ParamCheck::keepout_negative);
  CHECK(with([](HnnParams& p) { p.keepout_strength = -1; }) == ParamCheck::keepout_negative);
  CHECK(with([](HnnParams& p) { p.keepout_strength = std::nan(""); }) == ParamCheck::not_finite);
  CHECK(with([](HnnParams& p) { p.keepout_radius_cells = 33; }) == ParamCheck::keepout_above_capacity);
  CHECK(with([](HnnParams& p) {
          p.keepout_radius_cells = 3.7;
          p.keepout_strength = 10;
        }) == ParamCheck::ok);
  // The keep-out's penalty counts in the exponent budget, but only with a radius.
  CHECK(with([](HnnParams& p) {
          p.keepout_radius_cells = 3.7;
          p.keepout_strength = 1e9;
        }) == ParamCheck::decay_too_steep);
  CHECK(with([](HnnParams& p) { p.keepout_strength = 1e9; }) == ParamCheck::ok);
}

TEST_CASE("A compact planner refuses a robot radius beyond its saturated distances", "[core][params]") {
  static Planner<10, 10, 100, 15, PlannerMemory::compact> planner;
  HnnParams p;
  p.robot_radius_cells = 15.9;
  CHECK(planner.set_params(p) == ParamCheck::ok);
  p.robot_radius_cells = 16.0;
  CHECK(planner.set_params(p) == ParamCheck::radius_above_capacity);
  p.robot_radius_cells = 1.0;
  p.dsafe_cells = 16.0;
  CHECK(planner.set_params(p) == ParamCheck::dsafe_above_capacity);
  p.dsafe_cells = 5.0;
  p.keepout_radius_cells = 15.5;
  CHECK(planner.set_params(p) == ParamCheck::keepout_above_capacity);
}

TEST_CASE("A planner refuses bad parameters and reports bad_params until fixed", "[core][params]") {
  static Planner<10, 10> planner;
  HnnParams p;
  p.A = 8.0;
  CHECK(planner.set_params(p) == ParamCheck::a_not_above_2md);
  CHECK(planner.plan(Cell{0, 0}, Cell{9, 9}, SweepBudget{}) == PlanStatus::bad_params);
  CHECK(planner.set_params(HnnParams{}) == ParamCheck::ok);
  CHECK(planner.plan(Cell{0, 0}, Cell{9, 9}, SweepBudget{}) == PlanStatus::ok);
}

// The C-space radius for a clearance to obstacle surfaces: every cell the
// planner leaves free (d^2 >= ceil(r^2)) has its centre at least the
// clearance from the nearest point of every obstacle cell's square, and
// the bound is the tightest such (one squared distance less would let a
// closer cell through).
TEST_CASE("surface_clearance_radius_cells keeps every free centre the clearance from every obstacle square",
          "[core][params]") {
  const auto gap = [](int a, int b) {
    const double ga = a > 0 ? a - 0.5 : 0.0, gb = b > 0 ? b - 0.5 : 0.0;
    return std::sqrt(ga * ga + gb * gb);
  };
  CHECK(surface_clearance_radius_cells(0.0) == 0.0);
  CHECK(surface_clearance_radius_cells(3.0) == Approx(std::sqrt(13.5)));  // 0.30 m at 0.1 m cells
  for (double clearance = 0.1; clearance < 12.0; clearance += 0.137) {
    const double r = surface_clearance_radius_cells(clearance);
    const long free_from = static_cast<long>(std::ceil(r * r));
    INFO("clearance " << clearance << " radius " << r);
    long closest_blocked = -1;
    for (int a = 0; a <= 16; ++a) {
      for (int b = 0; b <= a; ++b) {
        const long d2 = static_cast<long>(a) * a + static_cast<long>(b) * b;
        if (d2 >= free_from) {
          CHECK(gap(a, b) >= clearance - 1e-12);
        } else if (gap(a, b) < clearance) {
          closest_blocked = std::max(closest_blocked, d2);
        }
      }
    }
    CHECK(closest_blocked == free_from - 1);  // the tightest bound
  }
}
