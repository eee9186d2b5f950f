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
  Clock::time_point ends[4] = {};
  bool ended[4] = {false, false, false, false};
  const auto t0 = Clock::now();
  result.status = planner.plan(start, goal, budget, [&](PlanPhase phase) {
    const auto k = static_cast<std::size_t>(phase);
    ends[k] = Clock::now();
    ended[k] = true;
  });
  const auto t_end = Clock::now();
  result.sweeps = planner.last_sweeps();
  // A decision that stops early (a blocked start, no path) ends its last
  // phase at the end of the call.
  Clock::time_point previous = t0;
  double* phase_us[4] = {&result.times.edt_us, &result.times.cdt_us, &result.times.sweeps_us, &result.times.path_us};
  for (std::size_t k = 0; k < 4; ++k) {
    if (!ended[k]) break;
    *phase_us[k] = us(previous, ends[k]);
    previous = ends[k];
  }
  result.times.total_us = us(t0, t_end);
  return result;
}

}  // namespace safepath::posix
