// Unit conversions and sonar geometry of a Pioneer 2-DX (ARIA's p2dx.p).
// Values from ARIA's parameter files (p2dx.p, p2de.p, p2at.p).
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/sonar.h"

namespace safepath::hal::p2os {

struct RobotParams {
  const char* subclass;      // reported in the SYNC2 reply; ARIA must know it
  double dist_conv_mm;       // mm per XPOS/YPOS unit
  double angle_conv_rad;     // radians per THPOS unit (2*pi/4096)
  double range_conv_mm;      // mm per sonar unit
  double diff_conv_rad_s;    // rad/s = (R - L) / 2 * this
  double vel2_divisor_mm_s;  // mm/s per VEL2 count
  double robot_radius_mm;
  double max_speed_mm_s;  // MaxVelocity: no odometry step can be faster
  double max_turn_deg_s;  // MaxRVelocity
  std::size_t sonar_count;
  const SonarMount* sonar;
};

constexpr SonarMount kP2dxSonar[16] = {
    {69, 136, 90},    {114, 119, 50},  {148, 78, 30},     {166, 27, 10},      {166, -27, -10},   {148, -78, -30},
    {114, -119, -50}, {69, -136, -90}, {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150}, {-255, -27, -170},
    {-255, 27, 170},  {-237, 78, 150}, {-203, 119, 130},  {-157, 136, 90},
};

constexpr SonarMount kP2atSonar[16] = {
    {147, 136, 90},   {193, 119, 50},   {227, 78, 30},     {245, 27, 10},      {245, -27, -10},   {227, -78, -30},
    {193, -119, -50}, {147, -136, -90}, {-144, -136, -90}, {-189, -119, -130}, {-223, -78, -150}, {-241, -27, -170},
    {-241, 27, 170},  {-223, 78, 150},  {-189, 119, 130},  {-144, 136, 90},
};

constexpr RobotParams kP2dx = {"p2dx", 0.840,     0.0015339807878856412, 0.268, 0.0056, 20.0, 250.0, 2200.0, 500.0,
                               16,     kP2dxSonar};
// The P2-DE differs from the DX only in its encoders.
constexpr RobotParams kP2de = {"p2de", 0.969,     0.0015339807878856412, 0.268, 0.0056, 20.0, 250.0, 2200.0, 500.0,
                               16,     kP2dxSonar};
constexpr RobotParams kP2at = {"p2at", 1.320,     0.0015339807878856412, 0.268, 0.0034, 20.0, 500.0, 1200.0, 300.0,
                               16,     kP2atSonar};

// The parameter sets this firmware knows, by SYNC2 subclass.
constexpr const RobotParams* kKnownRobots[] = {&kP2dx, &kP2de, &kP2at};

// ASCII case-insensitive equality (ARIA lower-cases the subclass).
constexpr bool same_subclass(const char* a, const char* b) {
  for (int i = 0; i < 64; ++i) {
    char ca = a[i], cb = b[i];
    if (ca >= 'A' && ca <= 'Z') ca = static_cast<char>(ca - 'A' + 'a');
    if (cb >= 'A' && cb <= 'Z') cb = static_cast<char>(cb - 'A' + 'a');
    if (ca != cb) return false;
    if (ca == '\0') return true;
  }
  return false;
}

// The known parameter set named `subclass`, or nullptr.
constexpr const RobotParams* find_robot(const char* subclass) {
  for (const RobotParams* r : kKnownRobots)
    if (same_subclass(r->subclass, subclass)) return r;
  return nullptr;
}

}  // namespace safepath::hal::p2os
