// On-line planning in an unknown environment (paper, Section VI.2): the
// robot's own map starts empty (unknown = free), each decision folds in what
// the robot sensed, re-plans with the budgeted CDTGSIM and moves one cell
// along the steepest-ascent path. Storage is the planner's, fixed at compile
// time; a decision never allocates.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/plan/grid.h"
#include "core/plan/planner.h"
#include "core/plan/status.h"

namespace safepath {

struct CellObservation {
  Cell cell;
  bool obstacle;
};

struct Decision {
  PlanStatus status = PlanStatus::no_path;  // ok: `next` is the cell to move to
  Cell next{-1, -1};
};

template <int W, int H>
class GridExplorer {
 public:
  // Every decision's path holds at most one cell per map cell.
  using PlannerType = Planner<W, H>;

  // Forgets everything learned; the map becomes width x height of free cells.
  bool reset(int width, int height) { return planner_.resize(width, height); }
  ParamCheck set_params(const HnnParams& params) { return planner_.set_params(params); }
  void set_budget(const SweepBudget& budget) { budget_ = budget; }

  // Folds sensed cells into the robot's map; returns true if anything changed.
  bool observe(const CellObservation* observations, std::size_t count) {
    bool changed = false;
    for (std::size_t k = 0; k < count; ++k) {
      const Cell c = observations[k].cell;
      if (!planner_.contains(c) || planner_.obstacle(c) == observations[k].obstacle) continue;
      planner_.set_obstacle(c, observations[k].obstacle);
      changed = true;
    }
    return changed;
  }

  // One decision from `position` toward `goal` on the map learned so far.
  Decision decide(Cell position, Cell goal) {
    Decision decision;
    decision.status = planner_.plan(position, goal, budget_);
    if (decision.status == PlanStatus::ok) {
      decision.next = planner_.path().size() > 1 ? planner_.path_cell(1) : position;
    }
    return decision;
  }

  const PlannerType& planner() const { return planner_; }

 private:
  PlannerType planner_;
  SweepBudget budget_{};
};

}  // namespace safepath
