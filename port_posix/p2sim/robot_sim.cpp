#include "port_posix/p2sim/robot_sim.h"

#include <algorithm>
#include <cmath>

#include "hal/p2os/commands.h"

namespace safepath::posix {
namespace {

namespace cmd = hal::p2os::command;
using hal::p2os::Packet;
using hal::p2os::PacketWriter;

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint64_t kPhysicsStepUs = 10000;

double approach(double value, double target, double up, double down, double dt) {
  const bool speeding_up = std::fabs(target) > std::fabs(value) && (value * target >= 0.0);
  const double rate = speeding_up ? up : down;
  const double step = rate * dt;
  if (std::fabs(target - value) <= step) return target;
  return value + (target > value ? step : -step);
}

}  // namespace

RobotSim::RobotSim(const GridMap& world, const SimConfig& config, TruePose start)
    : world_(world), config_(config), pose_(start), odometry_origin_(start), rng_(config.seed) {
  reset_link(0);
}

void RobotSim::reset_link(std::uint64_t now_us) {
  parser_.reset();
  out_.clear();
  sim_time_us_ = now_us;
  last_command_us_ = now_us;
  next_sip_us_ = next_sonar_us_ = now_us;
  first_sip_us_ = 0;
  v_mm_s_ = w_deg_s_ = 0.0;
  moving_to_distance_ = turning_to_heading_ = false;
  move_remaining_mm_ = 0.0;
  stalled_ = false;
  bumpers_ = 0;
  link_ = Link::waiting;
  sync_stage_ = 0;
  close_requested_ = false;
  motors_enabled_ = false;
  target_v_mm_s_ = target_w_deg_s_ = 0.0;
  max_v_mm_s_ = config_.max_trans_mm_s;
  max_w_deg_s_ = config_.max_rot_deg_s;
  trans_accel_ = config_.trans_accel_mm_s2;
  trans_decel_ = config_.trans_decel_mm_s2;
  rot_accel_ = config_.rot_accel_deg_s2;
  sonar_on_ = true;
  watchdog_stopped_ = false;
  pending_readings_.clear();
}

void RobotSim::receive(const std::uint8_t* data, std::size_t size, std::uint64_t now_us) {
  for (std::size_t i = 0; i < size; ++i) {
    if (parser_.feed(data[i], now_us) == hal::p2os::PacketParser::Result::packet) handle(parser_.packet(), now_us);
  }
}

void RobotSim::handle(const Packet& p, std::uint64_t now_us) {
  if (commands_seen_.size() < 100000) commands_seen_.push_back(p.type);
  if (link_ == Link::waiting) {
    handle_waiting(p);
    if (link_ == Link::open) {
      last_command_us_ = now_us;
      next_sip_us_ = sim_time_us_ + config_.sip_period_us;
      next_sonar_us_ = sim_time_us_;
    }
    return;
  }
  handle_open(p, now_us);
}

// Wait state (section 10): a bare ID 0 is SYNC0 and restarts the handshake
// at any point; bare 1 and 2 continue it; an ID 2 with an argument is CLOSE
// (ARIA's CLOSE(1)), never SYNC2; OPEN (ID 1, bare or with an argument) is
// accepted only after SYNC2.
void RobotSim::handle_waiting(const Packet& p) {
  const bool bare = !p.has_argument();
  if (p.type == hal::p2os::packet_type::kSync0 && bare) {
    PacketWriter w(hal::p2os::packet_type::kSync0);
    send(w);
    sync_stage_ = 1;
  } else if (p.type == cmd::kOpen && sync_stage_ >= 3) {
    link_ = Link::open;
    motors_enabled_ = false;  // until ENABLE 1
    close_requested_ = false;
  } else if (p.type == hal::p2os::packet_type::kSync1 && bare && sync_stage_ == 1) {
    PacketWriter w(hal::p2os::packet_type::kSync1);
    send(w);
    sync_stage_ = 2;
  } else if (p.type == hal::p2os::packet_type::kSync2 && bare && sync_stage_ == 2) {
    PacketWriter w(hal::p2os::packet_type::kSync2);
    w.c_string(config_.name.c_str()).c_string("Pioneer").c_string(config_.robot->subclass);
    send(w);
    sync_stage_ = 3;
  } else if (p.type == cmd::kClose && !bare) {
    sync_stage_ = 0;  // CLOSE while not open: nothing to close
  }
}

void RobotSim::handle_open(const Packet& p, std::uint64_t now_us) {
  last_command_us_ = now_us;
  watchdog_stopped_ = false;  // any packet revives the robot at its last commanded speeds
  std::int32_t arg = 0;
  const bool has_int = p.int_argument(arg);
  switch (p.type) {
    case cmd::kPulse:
    case cmd::kOpen:
      break;
    case cmd::kClose:
      motors_enabled_ = false;
      stop_targets();
      v_mm_s_ = w_deg_s_ = 0.0;
      link_ = Link::waiting;
      sync_stage_ = 0;
      close_requested_ = true;
      break;
    case cmd::kEnable:
      // Commands sent while the motors were off are not kept: ENABLE
      // starts from standing, either way.
      if (has_int) motors_enabled_ = arg != 0;
      if (has_int) stop_targets();
      break;
    case cmd::kSetA:
      if (has_int && arg > 0) trans_accel_ = arg;
      if (has_int && arg < 0) trans_decel_ = -arg;
      break;
    case cmd::kSetV:
      if (has_int && arg >= 0) max_v_mm_s_ = std::min<double>(arg, config_.max_trans_mm_s);
      break;
    case cmd::kSetRV:
      if (has_int && arg >= 0) max_w_deg_s_ = std::min<double>(arg, config_.max_rot_deg_s);
      break;
    case cmd::kSetRA:
      if (has_int && arg != 0) rot_accel_ = std::abs(arg);
      break;
    case cmd::kSetO:
      odometry_origin_ = pose_;
      break;
    case cmd::kVel:
      if (has_int && motors_enabled_) {
        target_v_mm_s_ = std::clamp<double>(arg, -max_v_mm_s_, max_v_mm_s_);
        moving_to_distance_ = false;
      }
      break;
    case cmd::kRVel:
    case cmd::kRotate:
      if (has_int && motors_enabled_) {
        target_w_deg_s_ = std::clamp<double>(arg, -max_w_deg_s_, max_w_deg_s_);
        turning_to_heading_ = false;
      }
      break;
    case cmd::kMove:
      if (has_int && motors_enabled_) {
        moving_to_distance_ = true;
        move_remaining_mm_ = arg;
      }
      break;
    case cmd::kHead:  // absolute, in the odometry frame (degrees, counter-clockwise)
      if (has_int && motors_enabled_) {
        turning_to_heading_ = true;
        heading_setpoint_rad_ = std::remainder(odometry_origin_.theta_rad + arg * kPi / 180.0, 2.0 * kPi);
      }
      break;
    case cmd::kDHead:  // relative to the current heading
      if (has_int && motors_enabled_) {
        turning_to_heading_ = true;
        heading_setpoint_rad_ = std::remainder(pose_.theta_rad + arg * kPi / 180.0, 2.0 * kPi);
      }
      break;
    case cmd::kDCHead:  // relative to the last heading setpoint
      if (has_int && motors_enabled_) {
        const double base = turning_to_heading_ ? heading_setpoint_rad_ : pose_.theta_rad;
        turning_to_heading_ = true;
        heading_setpoint_rad_ = std::remainder(base + arg * kPi / 180.0, 2.0 * kPi);
      }
      break;
    case cmd::kVel2:
      if (has_int && motors_enabled_) {
        moving_to_distance_ = turning_to_heading_ = false;
        // The packed value may arrive negated (0x1B): rebuild the 16 bits first.
        const std::uint16_t packed = static_cast<std::uint16_t>(static_cast<std::int16_t>(arg));
        const double left = static_cast<std::int8_t>(packed >> 8) * config_.robot->vel2_divisor_mm_s;
        const double right = static_cast<std::int8_t>(packed & 0xFF) * config_.robot->vel2_divisor_mm_s;
        target_v_mm_s_ = std::clamp((left + right) / 2.0, -max_v_mm_s_, max_v_mm_s_);
        const double w_rad = (right - left) / 2.0 * config_.robot->diff_conv_rad_s;
        target_w_deg_s_ = std::clamp(w_rad * 180.0 / kPi, -max_w_deg_s_, max_w_deg_s_);
      }
      break;
    case cmd::kStop:
      stop_targets();
      break;
    case cmd::kEStop:
      stop_targets();
      v_mm_s_ = w_deg_s_ = 0.0;
      break;
    case cmd::kSonar:
      if (has_int) sonar_on_ = arg != 0;
      break;
    case cmd::kConfig:
      if (config_.answer_config) {
        PacketWriter w(hal::p2os::packet_type::kConfig);
        w.c_string("Pioneer").c_string(config_.robot->subclass).c_string("SIM").u8(0);
        w.u16(500).u16(2200).u16(300).u16(2000).u16(500);      // top rot vel, trans vel, rot acc, trans acc, PWM
        w.c_string(config_.name.c_str()).u8(100).u8(0).u8(0);  // SIP cycle ms, host baud, aux baud
        w.u16(0).u16(1).u8(1);                                 // gripper, front sonar, rear sonar
        w.u16(110).u16(16570).u16(static_cast<std::uint16_t>(config_.watchdog_us / 1000));
        w.u8(0).u16(0).u16(0).u16(0).u16(0);     // -, stall PWM, stall count, joystick vel, rot vel
        w.u16(300).u16(1000).u16(300).u16(300);  // current rot vel, trans vel, rot acc, rot dec
        w.u16(40).u16(20).u16(0);                // rotation KP, KV, KI
        w.u16(300).u16(300);                     // trans acc, trans dec
        w.u16(40).u16(30).u16(0);                // translation KP, KV, KI
        w.u8(5).u8(5).u8(0).u8(static_cast<std::uint8_t>(config_.sonar_period_us / 1000));
        w.u8(0);  // autobaud: no baud switching
        send(w);
      }
      break;
    default:
      break;  // BATTERYINFO (62), SOUNDTOG, and every unknown command: ignored
  }
}

void RobotSim::advance(std::uint64_t now_us) {
  // Bounded: a caller that sleeps for a long time is caught up by at most
  // 10 simulated seconds at once.
  if (now_us > sim_time_us_ + 10000000) sim_time_us_ = now_us - 10000000;
  while (sim_time_us_ + kPhysicsStepUs <= now_us) {
    sim_time_us_ += kPhysicsStepUs;
    if (link_ == Link::open && !watchdog_stopped_ && sim_time_us_ > last_command_us_ + config_.watchdog_us) {
      watchdog_stopped_ = true;
      ++watchdog_trips_;
    }
    physics_step(static_cast<double>(kPhysicsStepUs) * 1e-6);
    if (link_ != Link::open) continue;
    while (sonar_on_ && next_sonar_us_ <= sim_time_us_) {
      fire_sonar(next_sonar_us_);
      next_sonar_us_ += config_.sonar_period_us;
    }
    while (next_sip_us_ <= sim_time_us_) {
      send_sip();
      next_sip_us_ += config_.sip_period_us;
    }
  }
}

void RobotSim::stop_targets() {
  target_v_mm_s_ = target_w_deg_s_ = 0.0;
  moving_to_distance_ = turning_to_heading_ = false;
  move_remaining_mm_ = 0.0;
}

// The speeds the position modes ask for now: the fastest profile that can
// still stop at the setpoint with the deceleration limit, capped by the
// SETV/SETRV maxima.
void RobotSim::steer(double dt, double& target_v, double& target_w) const {
  if (moving_to_distance_) {
    const double remaining = move_remaining_mm_;
    const double reachable = std::sqrt(2.0 * trans_decel_ * std::fabs(remaining));
    const double speed = std::min({max_v_mm_s_, reachable, std::fabs(remaining) / dt});
    target_v = remaining >= 0.0 ? speed : -speed;
  }
  if (turning_to_heading_) {
    const double error_deg = std::remainder(heading_setpoint_rad_ - pose_.theta_rad, 2.0 * kPi) * 180.0 / kPi;
    const double reachable = std::sqrt(2.0 * rot_accel_ * std::fabs(error_deg));
    const double rate = std::min({max_w_deg_s_, reachable, std::fabs(error_deg) / dt});
    target_w = error_deg >= 0.0 ? rate : -rate;
  }
}

void RobotSim::physics_step(double dt) {
  const bool driving = link_ == Link::open && motors_enabled_ && !watchdog_stopped_;
  double tv = target_v_mm_s_, tw = target_w_deg_s_;
  steer(dt, tv, tw);
  if (!driving) tv = tw = 0.0;
  v_mm_s_ = approach(v_mm_s_, tv, trans_accel_, trans_decel_, dt);
  w_deg_s_ = approach(w_deg_s_, tw, rot_accel_, rot_accel_, dt);
  pose_.theta_rad += w_deg_s_ * kPi / 180.0 * dt;
  pose_.theta_rad = std::remainder(pose_.theta_rad, 2.0 * kPi);
  const double nx = pose_.x_m + v_mm_s_ * 1e-3 * dt * std::cos(pose_.theta_rad);
  const double ny = pose_.y_m + v_mm_s_ * 1e-3 * dt * std::sin(pose_.theta_rad);
  if (v_mm_s_ != 0.0 && collides(nx, ny)) {
    if (!stalled_) ++contacts_;
    stalled_ = true;
    bumpers_ = v_mm_s_ > 0 ? static_cast<std::uint16_t>(0x1Fu << 9) : static_cast<std::uint16_t>(0x1Fu << 1);
    v_mm_s_ = 0.0;
    return;
  }
  if (v_mm_s_ != 0.0) {
    stalled_ = false;
    bumpers_ = 0;
  }
  pose_.x_m = nx;
  pose_.y_m = ny;
  if (moving_to_distance_) {
    const double moved = v_mm_s_ * dt;
    move_remaining_mm_ -= moved;
    if (std::fabs(move_remaining_mm_) < 0.5 && std::fabs(v_mm_s_) < 1.0) moving_to_distance_ = false;
  }
}

double RobotSim::odometry_heading_deg() const {
  return std::remainder(pose_.theta_rad - odometry_origin_.theta_rad, 2.0 * kPi) * 180.0 / kPi;
}

double RobotSim::odometry_distance_mm() const {
  return std::hypot(pose_.x_m - odometry_origin_.x_m, pose_.y_m - odometry_origin_.y_m) * 1000.0;
}

bool RobotSim::blocked_at(double x_m, double y_m) const {
  const double map_y = world_.height * config_.resolution_m - y_m;
  const int cx = static_cast<int>(std::floor(x_m / config_.resolution_m));
  const int cy = static_cast<int>(std::floor(map_y / config_.resolution_m));
  if (cx < 0 || cy < 0 || cx >= world_.width || cy >= world_.height) return true;
  return world_.is_blocked(cx, cy);
}

bool RobotSim::collides(double x_m, double y_m) const {
  const double r = config_.robot->robot_radius_mm * 1e-3;
  const double res = config_.resolution_m;
  const double top = world_.height * res;
  const int x0 = static_cast<int>(std::floor((x_m - r) / res)) - 1;
  const int x1 = static_cast<int>(std::floor((x_m + r) / res)) + 1;
  const int y0 = static_cast<int>(std::floor((top - y_m - r) / res)) - 1;
  const int y1 = static_cast<int>(std::floor((top - y_m + r) / res)) + 1;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const bool wall = cx < 0 || cy < 0 || cx >= world_.width || cy >= world_.height || world_.is_blocked(cx, cy);
      if (!wall) continue;
      // Nearest point of the cell's square to the disc centre.
      const double qx = std::clamp(x_m, cx * res, (cx + 1) * res);
      const double qy = std::clamp(top - y_m, cy * res, (cy + 1) * res);
      const double dx = qx - x_m;
      const double dy = qy - (top - y_m);
      if (dx * dx + dy * dy < r * r) return true;
    }
  }
  return false;
}

NearestObstacle RobotSim::nearest_obstacle() const {
  const double res = config_.resolution_m;
  const double top = world_.height * res;
  const int reach = static_cast<int>(std::ceil(2.0 / res));
  const int cx0 = static_cast<int>(std::floor(pose_.x_m / res));
  const int cy0 = static_cast<int>(std::floor((top - pose_.y_m) / res));
  NearestObstacle best{2.0, pose_.x_m, pose_.y_m};
  for (int cy = cy0 - reach; cy <= cy0 + reach; ++cy) {
    for (int cx = cx0 - reach; cx <= cx0 + reach; ++cx) {
      const bool wall = cx < 0 || cy < 0 || cx >= world_.width || cy >= world_.height || world_.is_blocked(cx, cy);
      if (!wall) continue;
      const double qx = std::clamp(pose_.x_m, cx * res, (cx + 1) * res);
      const double qy = std::clamp(top - pose_.y_m, cy * res, (cy + 1) * res);
      const double d = std::hypot(qx - pose_.x_m, qy - (top - pose_.y_m));
      if (d < best.distance_m) best = NearestObstacle{d, qx, top - qy, cx, cy};
    }
  }
  return best;
}

double RobotSim::clearance_m() const { return nearest_obstacle().distance_m - config_.robot->robot_radius_mm * 1e-3; }

// One ray of a sonar beam. Smooth walls reflect sound specularly: a ray
// that meets a wall face more than kSpecularLimitRad from its normal sends
// no echo back. Exposed (convex) corners scatter weakly: only rays in the
// main lobe (kCornerLobeRad off the axis) hear them. Without
// this, a 30-degree beam sees a wall it passes obliquely at the nearest
// point of the beam, and a mapper that puts echoes on the beam axis draws
// walls that are not there.
double RobotSim::cast_ray(double x_m, double y_m, double heading, double off_axis_rad) const {
  constexpr double kSpecularLimitRad = 40.0 * kPi / 180.0;
  constexpr double kCornerLobeRad = 8.0 * kPi / 180.0;
  const double res = config_.resolution_m;
  const double step = res * 0.25;
  const double limit = config_.sonar_max_range_mm * 1e-3;
  const double top = world_.height * res;
  const double c = std::cos(heading), s = std::sin(heading);
  int last_cx = static_cast<int>(std::floor(x_m / res));
  int last_cy = static_cast<int>(std::floor((top - y_m) / res));
  for (double d = 0.0; d <= limit; d += step) {
    const double px = x_m + d * c, py = y_m + d * s;
    const int cx = static_cast<int>(std::floor(px / res));
    const int cy = static_cast<int>(std::floor((top - py) / res));
    if (cx == last_cx && cy == last_cy) continue;
    if (blocked_at(px, py)) {
      const bool x_face = cx != last_cx, y_face = cy != last_cy;
      const auto wall = [&](int x, int y) {
        return x < 0 || y < 0 || x >= world_.width || y >= world_.height || world_.is_blocked(x, y);
      };
      const bool exposed_corner = !wall(last_cx, cy) && !wall(cx, last_cy);
      if (exposed_corner || (x_face && y_face)) return std::fabs(off_axis_rad) <= kCornerLobeRad ? d : limit;
      // Angle between the ray and the face normal.
      const double incidence = x_face ? std::atan2(std::fabs(s), std::fabs(c)) : std::atan2(std::fabs(c), std::fabs(s));
      return incidence <= kSpecularLimitRad ? d : limit;
    }
    last_cx = cx;
    last_cy = cy;
  }
  return limit;
}

// The nearest echo of one disc's beam, sampled by five rays across its width (m).
double RobotSim::beam_range_m(std::size_t disc) const {
  const auto& m = config_.robot->sonar[disc];
  const double c = std::cos(pose_.theta_rad);
  const double s = std::sin(pose_.theta_rad);
  const double sx = pose_.x_m + (m.x_mm * c - m.y_mm * s) * 1e-3;
  const double sy = pose_.y_m + (m.x_mm * s + m.y_mm * c) * 1e-3;
  const double axis = pose_.theta_rad + m.heading_deg * kPi / 180.0;
  double nearest = config_.sonar_max_range_mm * 1e-3;
  const double half = config_.sonar_beam_deg * 0.5 * kPi / 180.0;
  for (int k = -2; k <= 2; ++k) nearest = std::min(nearest, cast_ray(sx, sy, axis + half * k / 2.0, half * k / 2.0));
  return nearest;
}

// One disc per array fires every 40 ms, in order 0..7 and 8..15, and
// reports the nearest echo of its beam, with noise and, when asked, the
// faults of real sonar (spurious short echoes, lost echoes, crosstalk).
void RobotSim::fire_sonar(std::uint64_t) {
  const auto& robot = *config_.robot;
  std::uniform_real_distribution<double> noise(-config_.sonar_noise_mm, config_.sonar_noise_mm);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const SonarFaults& faults = config_.sonar_faults;
  for (std::size_t array = 0; array < 2; ++array) {
    const std::size_t disc = array * 8 + static_cast<std::size_t>(sonar_index_);
    if (disc >= robot.sonar_count) continue;
    double mm = std::clamp(beam_range_m(disc) * 1000.0 + noise(rng_), 0.0, config_.sonar_max_range_mm);
    if (faults.any()) {  // no draws otherwise: a run without faults is unchanged
      const double u = unit(rng_);
      if (u < faults.spurious_short_rate) {
        mm = 200.0 + unit(rng_) * 800.0;
      } else if (u < faults.spurious_short_rate + faults.lost_rate) {
        mm = config_.sonar_max_range_mm;
      } else if (u < faults.spurious_short_rate + faults.lost_rate + faults.crosstalk_rate) {
        const std::size_t first = array * 8;
        const std::size_t neighbour =
            disc == first ? disc + 1 : (disc == first + 7 || unit(rng_) < 0.5 ? disc - 1 : disc + 1);
        if (neighbour < robot.sonar_count)
          mm = std::clamp(beam_range_m(neighbour) * 1000.0, 0.0, config_.sonar_max_range_mm);
      }
    }
    if (static_cast<int>(disc) == config_.stuck_disc) mm = config_.stuck_range_mm;
    const auto raw = static_cast<std::uint16_t>(std::lround(mm / robot.range_conv_mm));
    if (pending_readings_.size() >= hal::p2os::kMaxSipReadings) pending_readings_.erase(pending_readings_.begin());
    pending_readings_.push_back({static_cast<std::uint8_t>(disc), raw});
  }
  sonar_index_ = (sonar_index_ + 1) % 8;
}

void RobotSim::send_sip() {
  const auto& robot = *config_.robot;
  hal::p2os::Sip sip;
  const double dx = (pose_.x_m - odometry_origin_.x_m) * 1000.0;
  const double dy = (pose_.y_m - odometry_origin_.y_m) * 1000.0;
  const double a = odometry_origin_.theta_rad;
  const double ox = std::cos(a) * dx + std::sin(a) * dy;
  const double oy = -std::sin(a) * dx + std::cos(a) * dy;
  const double oth = std::remainder(pose_.theta_rad - a, 2.0 * kPi);
  sip.moving = v_mm_s_ != 0.0 || w_deg_s_ != 0.0;
  sip.x_raw = static_cast<std::uint16_t>(std::lround(ox / robot.dist_conv_mm) & 0x7FFF);
  sip.y_raw = static_cast<std::uint16_t>(std::lround(oy / robot.dist_conv_mm) & 0x7FFF);
  sip.theta_raw = static_cast<std::int16_t>(std::lround(oth / robot.angle_conv_rad));
  const double w_rad = w_deg_s_ * kPi / 180.0;
  sip.left_mm_s = static_cast<std::int16_t>(std::lround(v_mm_s_ - w_rad / robot.diff_conv_rad_s));
  sip.right_mm_s = static_cast<std::int16_t>(std::lround(v_mm_s_ + w_rad / robot.diff_conv_rad_s));
  sip.battery_decivolts = 130;
  sip.stall_bumpers = static_cast<std::uint16_t>(bumpers_ | (stalled_ ? 0x0101u : 0u));
  sip.flags = static_cast<std::uint16_t>((motors_enabled_ ? 1u : 0u) | (sonar_on_ ? 0x6u : 0u));
  sip.reading_count = pending_readings_.size();
  std::copy(pending_readings_.begin(), pending_readings_.end(), sip.readings);
  pending_readings_.clear();
  if (first_sip_us_ == 0) first_sip_us_ = sim_time_us_ == 0 ? 1 : sim_time_us_;
  PacketWriter w(0);
  hal::p2os::encode_sip(sip, w);
  const std::uint8_t* bytes = w.finish();
  out_.insert(out_.end(), bytes, bytes + w.size());
}

void RobotSim::send(PacketWriter& w) {
  const std::uint8_t* bytes = w.finish();
  out_.insert(out_.end(), bytes, bytes + w.size());
}

}  // namespace safepath::posix
