// Which sonar discs still tell the truth. A disc is marked dead when its
// readings cannot come from the world:
// - the same echo range (within kStuckToleranceMm) for stuck_after_us while
//   the robot moved stuck_motion_m or turned stuck_turn_rad: a range that
//   does not change while the disc sweeps the room is a stuck transducer;
// - the same range below min_range_mm (the transducer's blanking distance,
//   which no real echo beats) for impossible_after_us, moving or not: a
//   disc stuck at 0 would otherwise hold the speed law at zero for ever.
// A dead disc is ignored by the map and the speed law and reported; it
// comes back after kReviveReadings readings in a row away from its stuck
// value. No-echo readings (at the sonar limit) say nothing either way.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/math/elementary.h"
#include "core/nav/grid_pose.h"

namespace safepath {

struct SonarHealthConfig {
  double min_range_mm = 100.0;
  double no_echo_mm = 4900.0;  // at or beyond: the disc heard nothing (a Pioneer reports about 5 m)
  std::uint64_t impossible_after_us = 2000000;
  std::uint64_t stuck_after_us = 5000000;
  double stuck_motion_m = 0.5;
  double stuck_turn_rad = 0.8;  // about 45 degrees
};

template <std::size_t MaxDiscs>
class SonarHealth {
 public:
  static constexpr double kStuckToleranceMm = 1.0;
  static constexpr int kReviveReadings = 5;

  void configure(const SonarHealthConfig& config) {
    config_ = config;
    reset();
  }
  void reset() {
    for (Disc& d : discs_) d = Disc{};
    dead_mask_ = 0;
  }

  // One reading of `disc` at now_us, the robot at (x_m, y_m, heading_rad);
  // no_echo: the reading is at the sonar's limit.
  void observe(std::size_t disc, double range_mm, bool no_echo, std::uint64_t now_us, double x_m, double y_m,
               double heading_rad) {
    if (disc >= MaxDiscs) return;
    Disc& d = discs_[disc];
    const bool same = d.have_run && std::fabs(range_mm - d.run_range_mm) <= kStuckToleranceMm;
    if (d.dead) {
      d.revive_count = same || no_echo ? 0 : static_cast<std::uint8_t>(d.revive_count + 1);
      if (d.revive_count >= kReviveReadings) {
        d = Disc{};
        dead_mask_ &= ~bit(disc);
      }
      return;
    }
    if (no_echo) {
      d.have_run = false;
      return;
    }
    if (!same) {
      d.have_run = true;
      d.run_range_mm = static_cast<float>(range_mm);
      d.run_start_us = now_us;
      d.run_x_m = static_cast<float>(x_m);
      d.run_y_m = static_cast<float>(y_m);
      d.run_heading_rad = static_cast<float>(heading_rad);
      return;
    }
    const std::uint64_t held_us = now_us - d.run_start_us;
    const bool impossible = range_mm < config_.min_range_mm && held_us >= config_.impossible_after_us;
    const double moved_m = math::hypot(x_m - d.run_x_m, y_m - d.run_y_m);
    const double turned_rad = std::fabs(wrap_angle(heading_rad - d.run_heading_rad));
    const bool swept = moved_m >= config_.stuck_motion_m || turned_rad >= config_.stuck_turn_rad;
    if (impossible || (swept && held_us >= config_.stuck_after_us)) {
      d.dead = true;
      d.revive_count = 0;
      dead_mask_ |= bit(disc);
    }
  }

  bool dead(std::size_t disc) const { return disc < MaxDiscs && discs_[disc].dead; }
  // One bit per disc (disc 0 = bit 0), set while it is dead.
  std::uint32_t dead_mask() const { return dead_mask_; }

 private:
  static_assert(MaxDiscs <= 32, "the dead mask holds 32 discs");
  static constexpr std::uint32_t bit(std::size_t disc) { return std::uint32_t{1} << disc; }

  // Floats: millimetre and centimetre precision is plenty here, and the
  // firmware's RAM is counted.
  struct Disc {
    std::uint64_t run_start_us = 0;
    float run_range_mm = 0.0f;
    float run_x_m = 0.0f;
    float run_y_m = 0.0f;
    float run_heading_rad = 0.0f;
    std::uint8_t revive_count = 0;
    bool have_run = false;
    bool dead = false;
  };

  SonarHealthConfig config_{};
  Disc discs_[MaxDiscs] = {};
  std::uint32_t dead_mask_ = 0;
};

}  // namespace safepath
