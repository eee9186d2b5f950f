// The forward speed near space that nothing has shown to be free.
//
// Why it is needed besides the proximity guard: a thin wall met on a
// diagonal heading is invisible to the sonar ring. Both its faces are met
// beyond the specular limit, the discs that would meet it steeply look past
// its end into the opening beside it, and the end itself answers only a ray
// that passes within a few centimetres of it. The map then holds nothing
// there, the plan runs beside the end, and the first echo can come when the
// robot is already closer than it needs to stop at full speed. A no-echo
// reading proves nothing here: it is also what that wall answers.
//
// What counts as seen free (HimmGrid::seen_free): a cell that a ray ending
// in an echo has crossed since the cell was last raised, with no certainty
// left, or that the robot's disc has covered. Near any other cell, an
// obstacle the map holds included (the guard's map check leaves the cells
// ahead to the echoes and the path), the robot drives at most
// `speed_mm_s`: the speed is limited
// so that latency and braking (as in the proximity guard) end before the
// disc, grown by margin_mm, comes nearer such a cell than it already is,
// but never below speed_mm_s. The rule slows the robot, it never stops it:
// exploring means driving into unseen space, and at 100 mm/s latency and
// braking take 42 mm, so the guard has time for a corner that answers late.
// The arc is sampled every step_m: an approach shorter than half a step
// can fall between two samples, but the cells under the body are seen free
// (HimmGrid::mark_body), so every unseen cell's square lies at least the
// radius less half a cell's diagonal from the centre, and such an approach
// gains at most (step/2)^2 / (2 * that) (1.7 mm at 0.05 m and 0.1 m cells).
//
// No heap, integer distances to cells (on a part without an FPU each float
// operation is a library call), a bounded arc walk and scan.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/math/elementary.h"
#include "core/nav/arc_walk.h"
#include "core/nav/braking.h"
#include "core/nav/grid_pose.h"

namespace safepath {

struct UnseenSpaceConfig {
  double speed_mm_s = 100.0;  // the fastest towards a cell not seen free; 0: no limit
  double margin_mm = 50.0;    // added to the robot radius: how near the disc a cell counts
  double step_m = 0.05;       // arc sampling step
};

class UnseenSpaceLimit {
 public:
  static constexpr int kMaxSteps = 32;          // bounds the arc walk whatever the configuration
  static constexpr int kMaxSpan = 32;           // cells scanned each side of a sample, whatever the cell size
  static constexpr float kUnitsPerM = 4096.0f;  // integer distances, 0.24 mm units
  static constexpr std::int32_t kFar = 30000;   // offsets saturate here (7.3 m): squares stay in 32 bits

  // The highest forward speed (mm/s) for the commanded arc: speed_mm_s
  // when no cell that is not seen free lies where the grown disc would
  // approach it within the stopping distance. Map: any type with
  // inside(x, y) and seen_free(x, y), x along columns, square cells of
  // side cell_m. rotation_deg_s is counter-clockwise as the robot sees it
  // (P2OS RVEL), as for the guard.
  template <typename Map>
  static double speed_limit_mm_s(const Map& map, const GridPose& pose, double speed_mm_s, double rotation_deg_s,
                                 double cell_m, double robot_radius_mm, const UnseenSpaceConfig& config,
                                 double latency_s, double deceleration_mm_s2) {
    const double floor_mm_s = config.speed_mm_s;
    if (!(floor_mm_s > 0.0) || !(speed_mm_s > floor_mm_s) || !(cell_m > 0.0) || !(deceleration_mm_s2 > 0.0))
      return speed_mm_s;
    const double a = deceleration_mm_s2, t = latency_s > 0.0 ? latency_s : 0.0;
    const double needed_m = stopping_distance_mm(speed_mm_s, t, a) * 1e-3;
    const double step_m = config.step_m > 0.005 ? config.step_m : 0.005;
    int steps = static_cast<int>(needed_m / step_m) + 1;
    if (steps > kMaxSteps) steps = kMaxSteps;
    const float reach_m =
        static_cast<float>((robot_radius_mm + (config.margin_mm > 0.0 ? config.margin_mm : 0.0)) * 1e-3);
    const std::int32_t reach_units = to_units(reach_m), cell_units = to_units(static_cast<float>(cell_m));
    const std::int32_t reach = reach_units < kFar ? reach_units : kFar;
    const std::int32_t cell = cell_units > 0 ? cell_units : 1;
    const std::int32_t span = reach / cell + 1 < kMaxSpan ? reach / cell + 1 : kMaxSpan;
    const std::int32_t from_x = to_units(static_cast<float>(pose.x_m)), from_y = to_units(static_cast<float>(pose.y_m));
    // The commanded arc, as the proximity guard walks it.
    const math::SinCos heading = math::sin_cos(pose.heading_rad);
    ArcWalk arc(pose, static_cast<float>(heading.cos), static_cast<float>(heading.sin), speed_mm_s, rotation_deg_s,
                step_m);
    for (int s = 1; s <= steps; ++s) {
      arc.advance();
      const std::int32_t px = to_units(arc.x_m()), py = to_units(arc.y_m());
      const int cx = floor_div(px, cell), cy = floor_div(py, cell);
      for (int y = cy - span; y <= cy + span; ++y) {
        for (int x = cx - span; x <= cx + span; ++x) {
          if (!map.inside(x, y) || map.seen_free(x, y)) continue;
          const std::int32_t d2 = square_d2(px, py, x, y, cell);
          // Nearer than the reach and nearer than where the robot stands:
          // this motion approaches an unseen cell.
          if (d2 >= reach * reach || d2 >= square_d2(from_x, from_y, x, y, cell)) continue;
          const double free_mm = (s - 1) * step_m * 1e3;
          const double v = speed_to_stop_within_mm_s(free_mm, t, a);
          return v > floor_mm_s ? v : floor_mm_s;
        }
      }
    }
    return speed_mm_s;
  }

 private:
  // Metres to units, floored, saturated far outside any map.
  static std::int32_t to_units(float m) {
    const float u = m * kUnitsPerM;
    if (!(u > -1.0e9f)) return -1000000000;
    if (u > 1.0e9f) return 1000000000;
    const std::int32_t i = static_cast<std::int32_t>(u);
    return static_cast<float>(i) > u ? i - 1 : i;
  }
  // floor(v / d) for d > 0.
  static int floor_div(std::int32_t v, std::int32_t d) {
    const std::int32_t q = v / d;
    return static_cast<int>((v % d != 0 && v < 0) ? q - 1 : q);
  }
  // Offset of p from the interval [lo, lo + size), saturated at kFar.
  static std::int32_t outside(std::int32_t p, std::int32_t lo, std::int32_t size) {
    const std::int32_t e = p < lo ? lo - p : (p >= lo + size ? p - lo - size : 0);
    return e < kFar ? e : kFar;
  }
  // Squared distance from a point to the square of cell (x, y), in units^2.
  static std::int32_t square_d2(std::int32_t px, std::int32_t py, int x, int y, std::int32_t cell) {
    const std::int32_t ex = outside(px, x * cell, cell), ey = outside(py, y * cell, cell);
    return ex * ex + ey * ey;
  }
};

}  // namespace safepath
