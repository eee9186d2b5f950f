// The wheels: velocity commands, odometry and contact state.
#pragma once

#include <cstdint>

namespace safepath::hal {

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

enum class DriveStatus : unsigned char {
  ok,
  not_connected,  // the link is down: the command was not sent
  rejected,       // out of range for this robot
};

class Drive {
 public:
  Drive() = default;
  Drive(const Drive&) = delete;
  Drive& operator=(const Drive&) = delete;
  virtual ~Drive() = default;

  // Translational [mm/s] and rotational [deg/s, counter-clockwise] velocity.
  [[nodiscard]] virtual DriveStatus set_velocity(std::int16_t translation_mm_s, std::int16_t rotation_deg_s) = 0;
  [[nodiscard]] virtual DriveStatus stop() = 0;
  virtual DriveState state() const = 0;
};

}  // namespace safepath::hal
