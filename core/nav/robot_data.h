// Plain data the robot's devices deliver and the navigator consumes: sonar
// readings with their mounting, and drive state with odometry. Defined in
// core/ so the data flows one way (hal/ uses these types; core/ includes
// nothing from hal/).
#pragma once

#include <cstdint>

namespace safepath {

struct SonarReading {
  std::uint8_t disc = 0;  // 0-based disc number (0-15 on a Pioneer 2-DX)
  std::uint16_t range_mm = 0;
  std::uint64_t time_us = 0;  // when the reading arrived
  bool valid = false;         // false: no echo decoded (range meaningless)
};

// Mounting of one disc in the robot frame (x forward, y left).
struct SonarMount {
  std::int16_t x_mm;
  std::int16_t y_mm;
  std::int16_t heading_deg;  // counter-clockwise from forward
};

// Odometry in the robot's own world frame: x forward at start, y left,
// theta counter-clockwise.
struct Pose {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double theta_deg = 0.0;
};

struct DriveState {
  Pose odometry;
  std::int16_t left_mm_s = 0;
  std::int16_t right_mm_s = 0;
  bool left_stalled = false;
  bool right_stalled = false;
  std::uint8_t front_bumpers = 0;  // one bit per switch
  std::uint8_t rear_bumpers = 0;
  bool motors_enabled = false;
  std::uint64_t time_us = 0;  // when this state was reported
};

}  // namespace safepath
