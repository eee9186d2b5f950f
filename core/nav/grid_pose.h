// The three frames, and every conversion between them:
// - map (GridPose): metres from the map's top-left corner, x along the
//   columns, y down the rows (as the cells), heading from +x towards +y,
//   that is clockwise as a map is drawn. The navigator, the planner's cells
//   and the follower work here.
// - odometry (Pose, robot_data.h): millimetres from where the robot's
//   odometry started, x forward then, y to the left, theta counter-clockwise
//   in degrees, as P2OS and most drives report it. from_odometry carries it
//   into the map frame from the map pose the robot had at that start.
// - world (WorldPose): metres from the map's bottom-left corner, x east
//   (along the columns), y north (up the rows), theta counter-clockwise
//   from east: a simulator's or a surveyed site's frame. world_to_map and
//   map_to_world flip y against the map's height.
// Rotation commands are counter-clockwise (degrees per second), so a turn
// towards the map's +y is a negative command (ccw_deg_s_from_map_rad_s).
#pragma once

#include <cmath>

#include "core/math/elementary.h"
#include "core/plan/grid.h"

namespace safepath {

constexpr double kPiValue = 3.14159265358979323846;

struct GridPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

// Wraps an angle to [-pi, pi]. Every angle the robot computes is a heading
// plus or minus at most one turn (|a| <= 3 pi): there one subtraction of
// 2 pi is exact (Sterbenz: a and 2 pi are within a factor 2), so the result
// is std::remainder(a, 2 pi) (bit for bit, but for the sign of a zero),
// without the libm fmod that costs
// a microcontroller 1.3 KB of flash and a loop per call. Larger angles lose
// a rounded multiple of 2 pi (no longer exact, still in range).
inline double wrap_angle(double a) {
  constexpr double kTwoPi = 2.0 * kPiValue;
  if (a > kPiValue) {
    a -= kTwoPi;
  } else if (a < -kPiValue) {
    a += kTwoPi;
  } else {
    return a;
  }
  if (a > kPiValue || a < -kPiValue) a -= kTwoPi * std::floor(a / kTwoPi + 0.5);
  return a;
}

// origin: the map pose at which odometry was (0, 0, 0).
inline GridPose from_odometry(const GridPose& origin, double x_mm, double y_mm, double theta_deg) {
  const math::SinCos heading = math::sin_cos(origin.heading_rad);
  const double c = heading.cos;
  const double s = heading.sin;
  const double fx = x_mm * 1e-3;
  const double ly = y_mm * 1e-3;
  // Forward is (c, s); left is (s, -c) in a y-down frame.
  return GridPose{origin.x_m + fx * c + ly * s, origin.y_m + fx * s - ly * c,
                  wrap_angle(origin.heading_rad - theta_deg * kPiValue / 180.0)};
}

struct WorldPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
};

// Exact: only y and the sense of the angle flip (a heading of 0 stays +0).
inline GridPose world_to_map(const WorldPose& w, double map_height_m) {
  return GridPose{w.x_m, map_height_m - w.y_m, 0.0 - w.theta_rad};
}
inline WorldPose map_to_world(const GridPose& m, double map_height_m) {
  return WorldPose{m.x_m, map_height_m - m.y_m, 0.0 - m.heading_rad};
}

// A turn rate in the map frame (radians per second towards +y) as a
// counter-clockwise rotation command in degrees per second.
inline double ccw_deg_s_from_map_rad_s(double map_rad_s) { return -map_rad_s * 180.0 / kPiValue; }

inline Cell cell_of(double x_m, double y_m, double resolution_m) {
  return Cell{static_cast<std::int32_t>(std::floor(x_m / resolution_m)),
              static_cast<std::int32_t>(std::floor(y_m / resolution_m))};
}

}  // namespace safepath
