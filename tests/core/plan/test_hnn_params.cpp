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
  CHECK(with([](HnnParams& p) { p.ks = 1e9; }) == ParamCheck::decay_too_steep);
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
