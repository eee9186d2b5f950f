// The last line of defence against contact: a short memory of raw sonar
// echoes, checked against the disc the robot will sweep before each command.
//
// Why it is needed besides the map: the HIMM map needs several hits before
// a cell becomes an obstacle, and a door jamb or a wall end answers a
// sonar only near the beam's axis, so the map can hold it as free while the
// robot drives at it. The follower's speed law sees only the front discs'
// current ranges, not what a side disc heard a second ago. Every echo is
// kept here for a few seconds as three points across the beam's core (the
// axis and half-way to each flank, where a corner is heard), and the
// forward speed is limited so that the robot can stop (latency and
// deceleration) before its disc comes within the guard radius of any of
// them along the arc it is commanded to drive. Turning in place sweeps no
// new space for a round robot, so rotation is never limited, and a motion
// that increases the clearance to a point it already overlaps is allowed
// (the way out).
//
// Fixed capacity, no heap; the oldest echo is overwritten when full. The
// frame is the navigator's: metres, x along columns, y down, heading from
// +x towards +y.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/grid_pose.h"

namespace safepath {

struct ProximityGuardConfig {
  double guard_margin_mm = 20.0;        // added to the robot radius: the closest the disc may come to an echo
  std::uint64_t keep_us = 4000000;      // how long an echo is remembered
  double max_echo_range_mm = 1500.0;    // farther echoes are not kept (they cannot matter within the horizon)
  double beam_core_rad = 0.13;          // the side points, half-way to the 15-degree flank
  double latency_s = 0.25;              // command to wheels: one tick, the link and the SIP cycle
  double deceleration_mm_s2 = 300.0;    // P2OS default TRANSDECEL
  double horizon_m = 0.5;               // along the arc: twice the latency travel and braking distance at 250 mm/s
  double step_m = 0.025;                // arc sampling step
};

template <std::size_t N>
class ProximityGuard {
 public:
  static constexpr std::size_t kCapacity = N;
  static constexpr int kMaxSteps = 64;  // bounds the arc walk whatever the configuration
  static constexpr float kSameEchoM2 = 0.03f * 0.03f;  // axis points this close are one echo

  void configure(const ProximityGuardConfig& c, double robot_radius_mm) {
    config_ = c;
    guard_radius_m_ = (robot_radius_mm + c.guard_margin_mm) * 1e-3;
    core_cos_ = std::cos(c.beam_core_rad);
    core_sin_ = std::sin(c.beam_core_rad);
    clear();
  }
  void clear() {
    count_ = 0;
    next_ = 0;
  }
  std::size_t size() const { return count_; }

  // One echo: the sensor's position, the beam axis (unit vector) and range.
  void add_echo(double sensor_x_m, double sensor_y_m, double axis_dx, double axis_dy, double range_mm, std::uint64_t now_us) {
    if (range_mm > config_.max_echo_range_mm) return;
    const double r = range_mm * 1e-3;
    // An echo where a remembered one already is (a wall seen again from
    // nearly the same place) refreshes that one instead of filling the memory.
    const float ax = static_cast<float>(sensor_x_m + axis_dx * r), ay = static_cast<float>(sensor_y_m + axis_dy * r);
    std::size_t slot = next_;
    bool refresh = false;
    for (std::size_t i = 0; i < count_; ++i) {
      const float dx = echoes_[i].x_m[0] - ax, dy = echoes_[i].y_m[0] - ay;
      if (dx * dx + dy * dy < kSameEchoM2) {
        slot = i;
        refresh = true;
        break;
      }
    }
    Echo& e = echoes_[slot];
    // Axis, then the axis turned each way by the core angle.
    const double dirs[3][2] = {{axis_dx, axis_dy},
                               {axis_dx * core_cos_ - axis_dy * core_sin_, axis_dx * core_sin_ + axis_dy * core_cos_},
                               {axis_dx * core_cos_ + axis_dy * core_sin_, -axis_dx * core_sin_ + axis_dy * core_cos_}};
    for (int k = 0; k < 3; ++k) {
      e.x_m[k] = static_cast<float>(sensor_x_m + dirs[k][0] * r);
      e.y_m[k] = static_cast<float>(sensor_y_m + dirs[k][1] * r);
    }
    e.time_us = now_us;
    if (refresh) return;
    next_ = (next_ + 1) % N;
    if (count_ < N) ++count_;
  }

  // The highest forward speed (mm/s, >= 0) at which the robot, driving the
  // arc of the given speed and rotation, can still stop before its disc
  // comes within the guard radius of a remembered echo. rotation_deg_s is
  // counter-clockwise as the robot sees it (P2OS RVEL).
  double speed_limit_mm_s(const GridPose& pose, double speed_mm_s, double rotation_deg_s, std::uint64_t now_us) const {
    if (speed_mm_s <= 0.0) return 0.0;
    double limit = limit_along(pose, speed_mm_s, rotation_deg_s, now_us);
    // At the lower speed the same rotation bends the arc more: check that arc too.
    if (limit < speed_mm_s && limit > 1.0) {
      const double tighter = limit_along(pose, limit, rotation_deg_s, now_us);
      if (tighter < limit) limit = tighter;
    }
    return limit;
  }

  // Free travel (m) along the commanded arc before the disc comes within
  // the guard radius of an echo; the horizon when nothing is in the way.
  // Only the first `needed_m` of the arc are walked (the horizon at most).
  double free_travel_m(const GridPose& pose, double speed_mm_s, double rotation_deg_s, std::uint64_t now_us,
                       double needed_m = 1e9) const {
    const float reach = static_cast<float>((needed_m < config_.horizon_m ? needed_m : config_.horizon_m) + config_.step_m +
                                           guard_radius_m_);
    const float rx = static_cast<float>(pose.x_m), ry = static_cast<float>(pose.y_m);
    // The points that can matter: remembered, recent and within reach.
    float px[3 * N];
    float py[3 * N];
    float start_d2[3 * N];
    std::size_t near = 0;
    for (std::size_t i = 0; i < count_; ++i) {
      const Echo& e = echoes_[i];
      if (now_us - e.time_us > config_.keep_us) continue;
      for (int k = 0; k < 3; ++k) {
        const float dx = e.x_m[k] - rx, dy = e.y_m[k] - ry;
        const float d2 = dx * dx + dy * dy;
        if (d2 > reach * reach) continue;
        px[near] = e.x_m[k];
        py[near] = e.y_m[k];
        start_d2[near] = d2;
        ++near;
      }
    }
    if (near == 0) return config_.horizon_m;
    // Walk the arc in float (single-precision FPU on the M4F): the heading
    // turns by kappa * step per step (y down: a counter-clockwise rotation
    // lowers the heading).
    const double kappa = -rotation_deg_s * kPiValue / 180.0 / (speed_mm_s * 1e-3);  // rad per metre
    const double step = config_.step_m > 0.001 ? config_.step_m : 0.001;
    const double walked_m = needed_m < config_.horizon_m ? needed_m : config_.horizon_m;
    int steps = static_cast<int>(std::ceil(walked_m / step));
    if (steps > kMaxSteps) steps = kMaxSteps;
    const float turn_cos = static_cast<float>(std::cos(kappa * step)), turn_sin = static_cast<float>(std::sin(kappa * step));
    const float half_step = static_cast<float>(step * 0.5);
    float hx = static_cast<float>(std::cos(pose.heading_rad)), hy = static_cast<float>(std::sin(pose.heading_rad));
    float x = static_cast<float>(pose.x_m), y = static_cast<float>(pose.y_m);
    const float r2 = static_cast<float>(guard_radius_m_ * guard_radius_m_);
    for (int s = 1; s <= steps; ++s) {
      // Mid-step heading for the chord, then the new heading.
      const float nhx = hx * turn_cos - hy * turn_sin, nhy = hx * turn_sin + hy * turn_cos;
      x += (hx + nhx) * half_step;
      y += (hy + nhy) * half_step;
      hx = nhx;
      hy = nhy;
      for (std::size_t i = 0; i < near; ++i) {
        const float dx = px[i] - x, dy = py[i] - y;
        const float d2 = dx * dx + dy * dy;
        // Inside the guard radius and closer than where the robot stands:
        // this motion would push further into it.
        if (d2 < r2 && d2 < start_d2[i]) return (s - 1) * step;
      }
    }
    return config_.horizon_m;
  }

 private:
  struct Echo {
    float x_m[3];  // float: 0.1 mm over 100 m, half the memory
    float y_m[3];
    std::uint64_t time_us;
  };

  double limit_along(const GridPose& pose, double speed_mm_s, double rotation_deg_s, std::uint64_t now_us) const {
    // v * latency + v^2 / (2 a) <= free travel: the largest such v. The
    // arc beyond what this speed needs cannot lower it, so it is not walked.
    const double a = config_.deceleration_mm_s2, t = config_.latency_s;
    const double needed_mm = speed_mm_s * t + speed_mm_s * speed_mm_s / (2.0 * a);
    const double free_mm = free_travel_m(pose, speed_mm_s, rotation_deg_s, now_us, needed_mm * 1e-3) * 1000.0;
    if (free_mm >= needed_mm) return speed_mm_s;
    const double v = a * (std::sqrt(t * t + 2.0 * free_mm / a) - t);
    return v < speed_mm_s ? v : speed_mm_s;
  }

  ProximityGuardConfig config_{};
  double guard_radius_m_ = 0.27;
  double core_cos_ = 1.0;
  double core_sin_ = 0.0;
  Echo echoes_[N] = {};
  std::size_t count_ = 0;
  std::size_t next_ = 0;
};

}  // namespace safepath
