// The robot's pose in the map frame used by the navigator: metres from the
// map's top-left corner, x along columns, y down along rows (as the cells),
// heading measured from +x towards +y. Odometry (x forward, y left, theta
// counter-clockwise, as P2OS reports it) is carried into this frame from the
// pose the robot had when its odometry started.
#pragma once

#include <cmath>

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
  const double c = std::cos(origin.heading_rad);
  const double s = std::sin(origin.heading_rad);
  const double fx = x_mm * 1e-3;
  const double ly = y_mm * 1e-3;
  // Forward is (c, s); left is (s, -c) in a y-down frame.
  return GridPose{origin.x_m + fx * c + ly * s, origin.y_m + fx * s - ly * c,
                  wrap_angle(origin.heading_rad - theta_deg * kPiValue / 180.0)};
}

inline Cell cell_of(double x_m, double y_m, double resolution_m) {
  return Cell{static_cast<std::int32_t>(std::floor(x_m / resolution_m)),
              static_cast<std::int32_t>(std::floor(y_m / resolution_m))};
}

}  // namespace safepath
