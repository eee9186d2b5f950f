// Path following: turns the planned path into translational and rotational
// velocity. Forward speed is proportional to the free distance ahead (the
// paper: "proportional to the distances of forward obstacles, and limited
// under 250 mm/s"); the robot turns in place when the heading error is large
// and stops at the goal within a tolerance.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/math/elementary.h"
#include "core/nav/grid_pose.h"

namespace safepath {

struct FollowerConfig {
  double max_speed_mm_s = 250.0;
  double free_distance_gain_per_s = 0.5;  // mm/s per mm of free distance beyond the margin
  double stop_margin_mm = 250.0;          // no forward motion with less free space than this
  double turn_in_place_rad = 0.7;         // about 40 degrees
  double turn_gain_per_s = 1.5;           // rotation rate per radian of heading error
  double max_turn_deg_s = 60.0;
  double goal_tolerance_m = 0.15;
  // A goal closer to a wall than the robot can get (the stop margin holds it
  // back) counts as reached within this distance.
  double blocked_goal_tolerance_m = 0.3;
  double goal_slowdown_gain_per_s = 1.0;  // near the goal: v <= gain * distance
};

struct FollowerCommand {
  std::int16_t translation_mm_s = 0;
  std::int16_t rotation_deg_s = 0;  // counter-clockwise, as P2OS RVEL
  bool arrived = false;
};

// target: the look-ahead point on the path; goal: the path's end; free_mm:
// free distance ahead from the front sonars.
inline FollowerCommand follow(const GridPose& pose, double target_x_m, double target_y_m, double goal_x_m,
                              double goal_y_m, double free_mm, const FollowerConfig& c) {
  FollowerCommand out;
  const double to_goal = math::hypot(goal_x_m - pose.x_m, goal_y_m - pose.y_m);
  if (to_goal <= c.goal_tolerance_m) {
    out.arrived = true;
    return out;
  }
  const double bearing = math::atan2(target_y_m - pose.y_m, target_x_m - pose.x_m);
  const double error = wrap_angle(bearing - pose.heading_rad);  // > 0: target towards +y (to the robot's right)
  double turn_deg_s = ccw_deg_s_from_map_rad_s(c.turn_gain_per_s * error);
  if (turn_deg_s > c.max_turn_deg_s) turn_deg_s = c.max_turn_deg_s;
  if (turn_deg_s < -c.max_turn_deg_s) turn_deg_s = -c.max_turn_deg_s;
  double speed = 0.0;
  if (std::fabs(error) < c.turn_in_place_rad) {
    if (free_mm <= c.stop_margin_mm && to_goal <= c.blocked_goal_tolerance_m) {
      out.arrived = true;  // as close as the wall ahead allows
      return out;
    }
    speed = c.free_distance_gain_per_s * (free_mm - c.stop_margin_mm);
    const double near_goal = c.goal_slowdown_gain_per_s * to_goal * 1000.0;
    if (speed > near_goal) speed = near_goal;
    speed *= math::cos(error);  // less forward speed while still turning
    if (speed > c.max_speed_mm_s) speed = c.max_speed_mm_s;
    if (speed < 0.0) speed = 0.0;
  }
  out.translation_mm_s = static_cast<std::int16_t>(std::lround(speed));
  out.rotation_deg_s = static_cast<std::int16_t>(std::lround(turn_deg_s));
  return out;
}

}  // namespace safepath
