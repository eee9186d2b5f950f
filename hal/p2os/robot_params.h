// Unit conversions and sonar geometry of a Pioneer 2-DX (ARIA's p2dx.p).
// Facts: shared/research/p2os-protocol.md, sections 8 and 9.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/sonar.h"

namespace safepath::hal::p2os {

struct RobotParams {
  const char* subclass;          // reported in the SYNC2 reply; ARIA must know it
  double dist_conv_mm;           // mm per XPOS/YPOS unit
  double angle_conv_rad;         // radians per THPOS unit (2*pi/4096)
  double range_conv_mm;          // mm per sonar unit
  double diff_conv_rad_s;        // rad/s = (R - L) / 2 * this
  double vel2_divisor_mm_s;      // mm/s per VEL2 count
  double robot_radius_mm;
  std::size_t sonar_count;
  const SonarMount* sonar;
};

constexpr SonarMount kP2dxSonar[16] = {
    {69, 136, 90},     {114, 119, 50},    {148, 78, 30},     {166, 27, 10},
    {166, -27, -10},   {148, -78, -30},   {114, -119, -50},  {69, -136, -90},
    {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150}, {-255, -27, -170},
    {-255, 27, 170},   {-237, 78, 150},   {-203, 119, 130},  {-157, 136, 90},
};

constexpr RobotParams kP2dx = {"p2dx", 0.840, 0.0015339807878856412, 0.268, 0.0056, 20.0, 250.0, 16, kP2dxSonar};

}  // namespace safepath::hal::p2os
