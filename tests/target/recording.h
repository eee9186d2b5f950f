// What the host records for the on-target tests (tests/target/data/, made
// by record_target_data) and the target checks against: planner worlds
// with the host's paths, and a closed-loop run of the firmware tick on the
// simulated Pioneer as the bytes the robot sent, with the host's decoding
// and decisions per tick.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/nav/navigator.h"
#include "core/plan/planner.h"

namespace safepath::target {

struct PlannerCase {
  const char* name;
  const std::uint8_t* blocked_bits;  // 100 x 100 cells, row-major, bit (i % 8) of byte i / 8
  Cell start;
  Cell goal;
  std::uint32_t sweeps;  // 0: until converged
  PlanStatus status;
  std::uint32_t sweeps_run;
  std::uint16_t path_size;
  const std::uint8_t* path_xy;  // x, y per path cell
};

struct RecordedReading {
  std::uint8_t disc;
  std::uint8_t valid;
  std::uint16_t range_mm;
};

struct RecordedTick {
  std::uint32_t time_us;
  std::uint32_t robot_offset;  // bytes the robot sent since the previous tick
  std::uint16_t robot_count;
  std::uint32_t client_offset;  // bytes the client wrote during this tick
  std::uint16_t client_count;
  // The client's decoding, handed to the navigator.
  std::uint8_t link_up;
  double x_mm, y_mm, theta_deg;
  std::uint16_t reading_offset;  // into the readings table
  std::uint8_t reading_count;
  // The navigator's decision.
  std::int16_t translation_mm_s;
  std::int16_t rotation_deg_s;
  NavigatorState state;
  PlanStatus plan_status;
  std::uint16_t cells_changed;
};

}  // namespace safepath::target
