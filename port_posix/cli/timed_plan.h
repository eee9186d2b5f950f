// One planning decision with each pipeline phase timed on the host clock
// (the core itself never reads a clock).
#pragma once

#include <chrono>

#include "core/plan/planner.h"

namespace safepath::posix {

struct PhaseTimes {
  double edt_us = 0;
  double cdt_us = 0;
  double sweeps_us = 0;
  double path_us = 0;
  double total_us = 0;
};

struct TimedPlan {
  PlanStatus status = PlanStatus::bad_params;
  PhaseTimes times;
  SweepReport sweeps;
};

template <typename P>
TimedPlan timed_plan(P& planner, Cell start, Cell goal, const SweepBudget& budget) {
  using Clock = std::chrono::steady_clock;
  const auto us = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::micro>(b - a).count();
  };
  TimedPlan result;
  const auto t0 = Clock::now();
  planner.update_map();  // EDT + C-space (prepare() then finds the map clean)
  const auto t1 = Clock::now();
  result.status = planner.prepare(start, goal);  // checks + CDT
  const auto t2 = Clock::now();
  result.times.edt_us = us(t0, t1);
  result.times.cdt_us = us(t1, t2);
  if (result.status == PlanStatus::ok) {
    result.sweeps = planner.run_sweeps(budget);
    const auto t3 = Clock::now();
    result.status = planner.extract_path(start);
    const auto t4 = Clock::now();
    result.times.sweeps_us = us(t2, t3);
    result.times.path_us = us(t3, t4);
    result.times.total_us = us(t0, t4);
  } else {
    result.times.total_us = us(t0, t2);
  }
  return result;
}

}  // namespace safepath::posix
