// The wheels: velocity commands, odometry and contact state.
#pragma once

#include <cstdint>

#include "core/nav/robot_data.h"

namespace safepath::hal {

using Pose = safepath::Pose;
using DriveState = safepath::DriveState;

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

  // Translational [mm/s] and rotational [deg/s, counter-clockwise] velocity.
  [[nodiscard]] virtual DriveStatus set_velocity(std::int16_t translation_mm_s, std::int16_t rotation_deg_s) = 0;
  [[nodiscard]] virtual DriveStatus stop() = 0;
  virtual DriveState state() const = 0;

 protected:
  // Not virtual: implementations are never deleted through the interface,
  // and a virtual destructor would make every image link operator delete.
  ~Drive() = default;
};

}  // namespace safepath::hal
