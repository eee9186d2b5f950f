// The follower's aim point: which cell of the planned path the robot
// steers at. The farthest of the first `lookahead_cells` path cells whose
// chord from the robot's centre
//   - crosses no blocked (C-space) cell, since round a corner the chord to
//     a far cell cuts it, and the disc with it, by up to a cell or more;
//   - and crosses no cell nearer an obstacle than the path itself comes
//     there, within the keep-out zone (HnnParams::keepout_radius_cells):
//     the path keeps the margin to each obstacle cell's surface, and a
//     chord that cuts the bend takes it back. Where the path itself runs
//     through the zone (a narrow passage) the chord may come as near as
//     the path does.
// The robot's own cell is exempt from both (it may lie inside C-space or
// the zone after a new obstacle was mapped). Bounded: the look-ahead
// times kMaxChordSteps half-cell steps.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/nav/grid_pose.h"
#include "core/plan/grid.h"

namespace safepath {

constexpr int kMaxChordSteps = 64;         // half-cell steps of one chord
constexpr std::size_t kMaxLookAhead = 32;  // path cells considered at most

// PlannerT: blocked(Cell), clearance_sq(Cell), keepout_below_sq(),
// path_cell(i) and path().size() (core/plan/planner.h). The path must not
// be empty. Returns an index from 1 (0 for a one-cell path).
template <typename PlannerT>
std::size_t look_ahead_index(const PlannerT& planner, const GridPose& pose, double resolution_m,
                             std::size_t lookahead_cells) {
  const std::size_t cells = planner.path().size();
  if (cells < 2) return 0;
  std::size_t ahead = lookahead_cells < cells - 1 ? lookahead_cells : cells - 1;
  // The nearest the path comes to an obstacle inside the keep-out zone
  // over the first `ahead` cells: the floor for the chord to each of them.
  std::uint32_t floor_sq[kMaxLookAhead + 1] = {};
  if (ahead > kMaxLookAhead) ahead = kMaxLookAhead;
  std::uint32_t nearest = planner.keepout_below_sq();
  for (std::size_t k = 1; k <= ahead; ++k) {
    const std::uint32_t sq = planner.clearance_sq(planner.path_cell(k));
    if (sq < nearest) nearest = sq;
    floor_sq[k] = nearest;
  }
  // Float: the M4F's FPU is single precision, and cells are small numbers.
  const float res = static_cast<float>(resolution_m);
  const float x0 = static_cast<float>(pose.x_m) / res, y0 = static_cast<float>(pose.y_m) / res;
  const Cell here = cell_of(pose.x_m, pose.y_m, resolution_m);
  for (; ahead > 1; --ahead) {
    const Cell to = planner.path_cell(ahead);
    const float dx = static_cast<float>(to.x) + 0.5f - x0, dy = static_cast<float>(to.y) + 0.5f - y0;
    const float span = std::fabs(dx) > std::fabs(dy) ? std::fabs(dx) : std::fabs(dy);  // Chebyshev length
    int steps = static_cast<int>(span * 2.0f) + 1;
    if (steps > kMaxChordSteps) steps = kMaxChordSteps;
    const float step_x = dx / static_cast<float>(steps), step_y = dy / static_cast<float>(steps);
    bool clear = true;
    for (int k = 1; k <= steps && clear; ++k) {
      const float px = x0 + step_x * static_cast<float>(k), py = y0 + step_y * static_cast<float>(k);
      const Cell c{static_cast<std::int32_t>(px < 0.0f ? -1 : static_cast<int>(px)),
                   static_cast<std::int32_t>(py < 0.0f ? -1 : static_cast<int>(py))};
      if (c.x == here.x && c.y == here.y) continue;
      clear = !planner.blocked(c) && planner.clearance_sq(c) >= floor_sq[ahead];
    }
    if (clear) return ahead;
  }
  return ahead;
}

}  // namespace safepath
