// Stopping with a command latency and a constant deceleration: how far the
// robot travels before it stands, and the fastest speed that stands within
// a given distance. The proximity guard and the unseen-space limit both
// bound the forward speed by these.
#pragma once

#include <cmath>

namespace safepath {

// v * latency + v^2 / (2 a), in mm.
inline double stopping_distance_mm(double speed_mm_s, double latency_s, double deceleration_mm_s2) {
  return speed_mm_s * latency_s + speed_mm_s * speed_mm_s / (2.0 * deceleration_mm_s2);
}

// The largest v whose stopping distance is free_mm (>= 0).
inline double speed_to_stop_within_mm_s(double free_mm, double latency_s, double deceleration_mm_s2) {
  const double a = deceleration_mm_s2, t = latency_s;
  return a * (std::sqrt(t * t + 2.0 * free_mm / a) - t);
}

}  // namespace safepath
