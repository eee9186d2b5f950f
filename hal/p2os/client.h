// A portable, allocation-free P2OS client: the robot's sonar and drive over
// any serial port. Call service() from the control loop (every 100 ms or more
// often): it reads and parses bytes, runs the SYNC0/1/2 handshake with
// time-outs, retries and back-off, opens the robot, enables the motors and
// sonar, keeps the link alive and watches it.
//
// Safety contract (README, "The P2OS link"):
// - No valid SIP for kLinkTimeoutUs: link_lost. The client sends E_STOP,
//   VEL 0 and RVEL 0 at once and repeats them every kKeepAliveUs while the
//   link is down; it never sends a motion command or a bare PULSE then (a
//   PULSE would keep a moving robot's 2 s watchdog from stopping it).
// - SIPs again, or an implausible odometry step: recovering. Stops are
//   repeated until a SIP shows the wheels standing; only then connected,
//   with a zero command until the caller commands again.
// - link_lost for kReconnectAfterUs, or the port closed: a new handshake
//   (each SYNC0 preceded by E_STOP), rounds of kMaxAttempts with back-off.
// - A robot whose SYNC2 subclass is not this client's parameter set is
//   refused (CLOSE, never driven) unless the caller accepts any robot.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/math/elementary.h"
#include "hal/drive.h"
#include "hal/p2os/commands.h"
#include "hal/p2os/packet.h"
#include "hal/p2os/robot_params.h"
#include "hal/p2os/sip.h"
#include "hal/robot_link.h"
#include "hal/serial_port.h"
#include "hal/sonar.h"

namespace safepath::hal::p2os {

enum class LinkState : unsigned char {
  disconnected,  // not started, or closed
  syncing,       // SYNC0/1/2 handshake in progress (or waiting out a back-off)
  opening,       // OPEN sent, waiting for the first SIP
  connected,     // SIPs arriving, the robot is driven
  link_lost,     // no SIP for kLinkTimeoutUs: stops repeated, reconnect later
  recovering,    // SIPs back (or odometry implausible): stops until the robot stands
  refused,       // wrong robot type or odometry that keeps jumping: never driven
};

constexpr const char* to_string(LinkState s) {
  switch (s) {
    case LinkState::disconnected:
      return "disconnected";
    case LinkState::syncing:
      return "syncing";
    case LinkState::opening:
      return "opening";
    case LinkState::connected:
      return "connected";
    case LinkState::link_lost:
      return "link_lost";
    case LinkState::recovering:
      return "recovering";
    case LinkState::refused:
      return "refused";
  }
  return "unknown";
}

enum class Refusal : unsigned char { none, unknown_robot, odometry_implausible };

constexpr const char* to_string(Refusal r) {
  switch (r) {
    case Refusal::none:
      return "none";
    case Refusal::unknown_robot:
      return "the robot's SYNC2 subclass does not match the robot parameters";
    case Refusal::odometry_implausible:
      return "odometry jumped implausibly too often";
  }
  return "unknown";
}

// Which robots the client drives.
enum class RobotMatch : unsigned char {
  same_subclass,  // only a robot whose SYNC2 subclass is the parameters' own
  any,            // the user named the parameters: drive whatever answers
};

class P2osClient final : public RobotLink, public Sonar, public Drive {
 public:
  static constexpr std::uint64_t kReplyTimeoutUs = 1000000;    // per SYNC step, as ARIA
  static constexpr std::uint64_t kLinkTimeoutUs = 400000;      // no SIP this long: link lost (4 SIP periods)
  static constexpr std::uint64_t kKeepAliveUs = 400000;        // resend commands (robot watchdog: 2 s)
  static constexpr std::uint64_t kReconnectAfterUs = 2000000;  // link_lost this long: handshake again
  static constexpr std::uint64_t kFirstBackoffUs = 1000000;    // pause after a failed handshake round
  static constexpr std::uint64_t kMaxBackoffUs = 8000000;
  static constexpr std::int16_t kStandingMmS = 10;        // both wheels at most this: standing
  static constexpr std::uint32_t kMaxOdometryFaults = 5;  // per connection, then refused
  static constexpr std::size_t kReadingCapacity = 64;

  P2osClient(SerialPort& port, const RobotParams& params, RobotMatch match = RobotMatch::same_subclass)
      : port_(port), params_(params), match_(match) {}

  // ---- RobotLink ----
  // Starts (or restarts) the handshake.
  void open(std::uint64_t now_us) override {
    refusal_ = Refusal::none;
    backoff_us_ = kFirstBackoffUs;
    start_handshake(now_us);
  }
  // ENABLE 0 then CLOSE, as ARIA disconnects.
  void close(std::uint64_t now_us) override {
    if (state_ == LinkState::disconnected) return;
    send_int(command::kEnable, 0, now_us);
    send_int(command::kClose, 1, now_us);
    state_ = LinkState::disconnected;
  }

  // One loop iteration of I/O at now_us.
  void service(std::uint64_t now_us) override {
    receive(now_us);
    switch (state_) {
      case LinkState::disconnected:
      case LinkState::refused:
        break;
      case LinkState::syncing:
      case LinkState::opening:
        if (now_us >= step_deadline_us_) retry(now_us);
        break;
      case LinkState::connected:
        if (sip_overdue(now_us)) {
          lose_link(now_us);
        } else {
          send_motion(now_us);
        }
        break;
      case LinkState::recovering:
        if (sip_overdue(now_us)) {
          lose_link(now_us);
        } else if (now_us >= last_stop_us_ + kKeepAliveUs) {
          send_stop(now_us);
        }
        break;
      case LinkState::link_lost:
        // A closed port reconnects at the next call with a later time, not
        // in the same tick: link_lost is always seen by the loop once.
        if ((port_closed_ && now_us > lost_since_us_) || now_us >= lost_since_us_ + kReconnectAfterUs) {
          start_handshake(now_us);
        } else if (now_us >= last_stop_us_ + kKeepAliveUs) {
          send_stop(now_us);
        }
        break;
    }
  }

  LinkState link_state() const { return state_; }
  // link_lost and recovering send stops of their own; only connected drives.
  bool ready() const override { return state_ == LinkState::connected; }
  std::uint32_t link_losses() const { return link_losses_; }
  std::uint32_t handshake_failures() const { return handshake_failures_; }
  std::uint32_t bad_packets() const { return parser_.bad_checksums() + parser_.bad_counts(); }
  std::uint32_t odometry_faults() const { return odometry_faults_total_; }
  std::uint32_t handshake_rounds() const { return handshake_rounds_; }
  bool ever_connected() const { return ever_connected_; }
  Refusal refusal() const { return refusal_; }
  const char* robot_subclass() const { return subclass_; }
  const RobotParams& params() const { return params_; }
  // Time of the last valid SIP (0 before the first).
  std::uint64_t last_sip_us() const { return last_sip_us_; }

  // Resets the robot's odometry to (0, 0, 0) (SETO); our pose follows.
  void reset_odometry(std::uint64_t now_us) {
    send_bare(command::kSetO, now_us);
    odometry_.restart_for_encoder_reset();
    have_theta0_ = true;
    theta0_raw_ = 0;  // after SETO the encoder frame is the robot pose at the reset
  }
  // Emergency stop that overrides deceleration.
  void emergency_stop(std::uint64_t now_us) {
    send_int(command::kEStop, 1, now_us);
    wanted_translation_ = wanted_rotation_ = 0;
  }
  // Sets each wheel directly (VEL2, in Vel2Divisor units of mm/s).
  DriveStatus set_wheels(std::int16_t left_mm_s, std::int16_t right_mm_s, std::uint64_t now_us) {
    if (state_ != LinkState::connected) return DriveStatus::not_connected;
    const long l = std::lround(left_mm_s / params_.vel2_divisor_mm_s);
    const long r = std::lround(right_mm_s / params_.vel2_divisor_mm_s);
    if (l < -128 || l > 127 || r < -128 || r > 127) return DriveStatus::rejected;
    const std::int16_t packed = static_cast<std::int16_t>(
        (static_cast<std::uint16_t>(static_cast<std::uint8_t>(l)) << 8) | static_cast<std::uint8_t>(r));
    send_int(command::kVel2, packed, now_us);
    // The keep-alive resends VEL/RVEL: make them the same motion.
    const double left = static_cast<double>(l) * params_.vel2_divisor_mm_s;
    const double right = static_cast<double>(r) * params_.vel2_divisor_mm_s;
    wanted_translation_ = sent_translation_ = static_cast<std::int16_t>(std::lround((left + right) / 2.0));
    wanted_rotation_ = sent_rotation_ =
        static_cast<std::int16_t>(std::lround((right - left) / 2.0 * params_.diff_conv_rad_s * 57.29577951308232));
    last_motion_us_ = now_us;
    return DriveStatus::ok;
  }

  // ---- Drive ----
  DriveStatus set_velocity(std::int16_t translation_mm_s, std::int16_t rotation_deg_s) override {
    wanted_translation_ = translation_mm_s;
    wanted_rotation_ = rotation_deg_s;
    return state_ == LinkState::connected ? DriveStatus::ok : DriveStatus::not_connected;
  }
  DriveStatus stop() override { return set_velocity(0, 0); }
  DriveState state() const override { return drive_; }

  // ---- Sonar ----
  SonarStatus take_readings(SonarReading* out, std::size_t capacity, std::size_t& count) override {
    count = 0;
    while (count < capacity && readings_head_ != readings_tail_) {
      out[count++] = readings_[readings_tail_];
      readings_tail_ = (readings_tail_ + 1) % kReadingCapacity;
    }
    if (state_ != LinkState::connected) return SonarStatus::not_connected;
    return count ? SonarStatus::ok : SonarStatus::no_data;
  }
  std::size_t disc_count() const override { return params_.sonar_count; }
  const SonarMount* mounts() const override { return params_.sonar; }
  std::uint32_t dropped_readings() const { return dropped_readings_; }

 private:
  static constexpr std::uint32_t kMaxAttempts = 10;

  bool sip_overdue(std::uint64_t now_us) const { return port_closed_ || now_us >= last_sip_us_ + kLinkTimeoutUs; }

  void receive(std::uint64_t now_us) {
    std::uint8_t buffer[256];
    // Bounded: at most 8 reads of 256 bytes per tick (far more than 100 ms at 115200 baud).
    for (int reads = 0; reads < 8; ++reads) {
      const SerialResult r = port_.read(buffer, sizeof buffer);
      if (r.status != SerialStatus::ok) port_closed_ = true;  // a fresh connection needs its own handshake
      if (r.status != SerialStatus::ok || r.bytes == 0) return;
      for (std::size_t i = 0; i < r.bytes; ++i) {
        if (parser_.feed(buffer[i], now_us) == PacketParser::Result::packet) handle(parser_.packet(), now_us);
      }
    }
  }

  void handle(const Packet& p, std::uint64_t now_us) {
    const bool is_sip = p.type == packet_type::kSipStopped || p.type == packet_type::kSipMoving;
    if (state_ == LinkState::refused || state_ == LinkState::disconnected) return;
    if (state_ == LinkState::syncing) {
      if (sync_step_ < 0) return;  // waiting out a back-off
      if (is_sip) {                // the robot is still open from an earlier client (or from us): close it, start over
        send_int(command::kClose, 1, now_us);
        sync_step_ = 0;
        step_deadline_us_ = now_us + 200000;
        return;
      }
      if (p.type != sync_step_) return;  // not the echo we wait for
      if (sync_step_ == 2) {
        read_identity(p);
        if (match_ == RobotMatch::same_subclass && !same_subclass(subclass_, params_.subclass)) {
          send_int(command::kClose, 1, now_us);
          state_ = LinkState::refused;
          refusal_ = Refusal::unknown_robot;
          return;
        }
      }
      ++sync_step_;
      if (sync_step_ <= 2) {
        send_sync(now_us);
      } else {
        send_int(command::kOpen, 1, now_us);
        state_ = LinkState::opening;
        step_deadline_us_ = now_us + kReplyTimeoutUs;
      }
      return;
    }
    if (!is_sip) return;  // CONFIG, ENCODER, unknown: not used
    Sip sip;
    if (!decode_sip(p, sip)) return;
    const std::uint64_t since_last_us = last_sip_us_ == 0 || now_us < last_sip_us_ ? 0 : now_us - last_sip_us_;
    last_sip_us_ = now_us;
    const bool standing = sip.left_mm_s <= kStandingMmS && sip.left_mm_s >= -kStandingMmS &&
                          sip.right_mm_s <= kStandingMmS && sip.right_mm_s >= -kStandingMmS;
    if (state_ == LinkState::opening) {
      send_int(command::kEnable, 1, now_us);
      send_int(command::kSonar, 1, now_us);
      state_ = LinkState::connected;
      ever_connected_ = true;
      odometry_faults_ = 0;
      backoff_us_ = kFirstBackoffUs;
      wanted_translation_ = wanted_rotation_ = 0;
    } else if (state_ == LinkState::link_lost) {
      state_ = LinkState::recovering;  // back: stop until the robot stands
      send_stop(now_us);
    }
    if (!absorb(sip, since_last_us, now_us)) {
      ++odometry_faults_;
      ++odometry_faults_total_;
      if (odometry_faults_ >= kMaxOdometryFaults) {
        send_stop(now_us);
        state_ = LinkState::refused;
        refusal_ = Refusal::odometry_implausible;
        return;
      }
      state_ = LinkState::recovering;
      send_stop(now_us);
      return;
    }
    if (state_ == LinkState::recovering && standing) {
      state_ = LinkState::connected;
      wanted_translation_ = wanted_rotation_ = sent_translation_ = sent_rotation_ = 0;
      last_motion_us_ = now_us;  // the stop just sent counts as the last command
    }
  }

  void lose_link(std::uint64_t now_us) {
    state_ = LinkState::link_lost;
    ++link_losses_;
    lost_since_us_ = now_us;
    wanted_translation_ = wanted_rotation_ = 0;
    send_stop(now_us);
  }

  // E_STOP (no deceleration ramp), then zero velocities: whichever arrives
  // first stops the robot, and none can start it.
  void send_stop(std::uint64_t now_us) {
    send_int(command::kEStop, 1, now_us);
    send_int(command::kVel, 0, now_us);
    send_int(command::kRVel, 0, now_us);
    last_stop_us_ = now_us;
  }

  void start_handshake(std::uint64_t now_us) {
    reconnecting_ = state_ != LinkState::disconnected;
    port_closed_ = false;
    parser_.reset();
    state_ = LinkState::syncing;
    sync_step_ = 0;
    attempts_ = 0;
    ++handshake_rounds_;
    send_sync(now_us);
  }

  // Returns false when the SIP's odometry step is beyond what the robot can
  // drive in the time since the previous SIP (the pose then re-syncs).
  bool absorb(const Sip& sip, std::uint64_t since_last_us, std::uint64_t now_us) {
    if (!have_theta0_) {
      have_theta0_ = true;
      theta0_raw_ = sip.theta_raw;
    }
    // One SIP period of slack on top of the time since the last valid SIP,
    // plus 50 mm and 5 degrees for encoder quantisation and jitter.
    const double window_s = static_cast<double>(since_last_us) * 1e-6 + 0.1;
    const double step_mm = params_.max_speed_mm_s * window_s + 50.0;
    const double turn_rad = (params_.max_turn_deg_s * window_s + 5.0) * 0.017453292519943295;
    const double max_step = step_mm / params_.dist_conv_mm;
    const double max_turn = turn_rad / params_.angle_conv_rad;
    const bool plausible = odometry_.update(sip, static_cast<std::int32_t>(max_step < 16384.0 ? max_step : 16384.0),
                                            static_cast<std::int32_t>(max_turn < 2048.0 ? max_turn : 2048.0));
    // A SIP whose odometry is impossible is likely a corrupted packet that
    // passed the 16-bit checksum: none of its fields is believed.
    if (!plausible) return false;
    // Deltas in the robot's encoder axes, turned into the frame of its pose
    // at the first SIP (x forward, y left).
    const double dx = static_cast<double>(odometry_.x_units()) * params_.dist_conv_mm;
    const double dy = static_cast<double>(odometry_.y_units()) * params_.dist_conv_mm;
    const double a = -static_cast<double>(theta0_raw_) * params_.angle_conv_rad;
    const math::SinCos turn = math::sin_cos(a);
    drive_.odometry.x_mm = dx * turn.cos - dy * turn.sin;
    drive_.odometry.y_mm = dx * turn.sin + dy * turn.cos;
    drive_.odometry.theta_deg =
        static_cast<double>(odometry_.theta_units()) * params_.angle_conv_rad * 57.29577951308232;
    drive_.left_mm_s = sip.left_mm_s;
    drive_.right_mm_s = sip.right_mm_s;
    // A contact shows in two SIPs in a row (a stalled robot stays stalled):
    // one SIP alone may be a corrupted packet the checksum let through.
    const std::uint16_t contact = static_cast<std::uint16_t>(sip.stall_bumpers & previous_stall_bumpers_);
    previous_stall_bumpers_ = sip.stall_bumpers;
    drive_.left_stalled = (contact & 0x0001u) != 0;
    drive_.right_stalled = (contact & 0x0100u) != 0;
    drive_.rear_bumpers = static_cast<std::uint8_t>((contact >> 1) & 0x7Fu);
    drive_.front_bumpers = static_cast<std::uint8_t>((contact >> 9) & 0x7Fu);
    drive_.motors_enabled = (sip.flags & 0x0001u) != 0;
    drive_.time_us = now_us;
    for (std::size_t k = 0; k < sip.reading_count; ++k) {
      if (sip.readings[k].disc >= params_.sonar_count) continue;  // more discs than this robot has
      SonarReading r;
      r.disc = sip.readings[k].disc;
      const double mm = sip.readings[k].range_raw * params_.range_conv_mm;
      r.range_mm = static_cast<std::uint16_t>(mm > 65535.0 ? 65535.0 : mm);
      r.time_us = now_us;
      r.valid = true;
      const std::size_t next = (readings_head_ + 1) % kReadingCapacity;
      if (next == readings_tail_) {  // full: drop the oldest, and count it
        readings_tail_ = (readings_tail_ + 1) % kReadingCapacity;
        ++dropped_readings_;
      }
      readings_[readings_head_] = r;
      readings_head_ = next;
    }
    return plausible;
  }

  void read_identity(const Packet& p) {
    // Three NUL-terminated strings: name, class, subclass.
    std::size_t at = 0;
    for (int field = 0; field < 2 && at < p.size; ++field) {
      while (at < p.size && p.data[at] != 0) ++at;
      ++at;
    }
    std::size_t n = 0;
    while (at < p.size && p.data[at] != 0 && n + 1 < sizeof subclass_) subclass_[n++] = static_cast<char>(p.data[at++]);
    subclass_[n] = '\0';
  }

  void retry(std::uint64_t now_us) {
    if (sync_step_ < 0) {  // the back-off is over: another round
      sync_step_ = 0;
      send_sync(now_us);
      return;
    }
    ++attempts_;
    state_ = LinkState::syncing;
    if (attempts_ >= kMaxAttempts) {  // give up this round; wait, then start again
      ++handshake_failures_;
      attempts_ = 0;
      sync_step_ = -1;
      step_deadline_us_ = now_us + backoff_us_;
      backoff_us_ = backoff_us_ * 2 > kMaxBackoffUs ? kMaxBackoffUs : backoff_us_ * 2;
      return;
    }
    if (attempts_ % 4 == 3) send_int(command::kOpen, 1, now_us);  // "may be connected but not open": dislodge
    sync_step_ = 0;
    send_sync(now_us);
  }

  void send_sync(std::uint64_t now_us) {
    // A robot still open from before hears SYNC0 as PULSE, which would
    // revive a watchdog-stopped robot at its last speed: stop it first (a
    // robot in the wait state ignores E_STOP).
    if (reconnecting_ && sync_step_ == 0) send_int(command::kEStop, 1, now_us);
    send_bare(static_cast<std::uint8_t>(sync_step_), now_us);
    step_deadline_us_ = now_us + kReplyTimeoutUs;
  }

  void send_motion(std::uint64_t now_us) {
    const bool changed = wanted_translation_ != sent_translation_ || wanted_rotation_ != sent_rotation_;
    if (changed || now_us > last_motion_us_ + kKeepAliveUs) {
      send_int(command::kVel, wanted_translation_, now_us);
      send_int(command::kRVel, wanted_rotation_, now_us);
      sent_translation_ = wanted_translation_;
      sent_rotation_ = wanted_rotation_;
      last_motion_us_ = now_us;
    }
  }

  void send_bare(std::uint8_t cmd, std::uint64_t now_us) {
    PacketWriter w(cmd);
    write(w, now_us);
  }
  void send_int(std::uint8_t cmd, std::int32_t value, std::uint64_t now_us) {
    PacketWriter w(cmd);
    w.int_argument(value);
    write(w, now_us);
  }
  void write(PacketWriter& w, std::uint64_t now_us) {
    const std::uint8_t* bytes = w.finish();
    (void)port_.write(bytes, w.size());  // a full or closed port shows up as a lost link
    last_sent_us_ = now_us;
  }

  SerialPort& port_;
  const RobotParams& params_;
  RobotMatch match_;
  PacketParser parser_;
  OdometryUnwrapper odometry_;
  LinkState state_ = LinkState::disconnected;
  int sync_step_ = 0;
  std::uint32_t attempts_ = 0;
  std::uint32_t handshake_failures_ = 0;
  std::uint32_t link_losses_ = 0;
  std::uint64_t step_deadline_us_ = 0;
  std::uint64_t last_sip_us_ = 0;
  std::uint64_t last_sent_us_ = 0;
  std::uint64_t last_motion_us_ = 0;
  std::uint64_t lost_since_us_ = 0;
  std::uint64_t last_stop_us_ = 0;
  std::uint64_t backoff_us_ = kFirstBackoffUs;
  std::uint32_t handshake_rounds_ = 0;
  std::uint32_t odometry_faults_ = 0;  // this connection
  std::uint32_t odometry_faults_total_ = 0;
  Refusal refusal_ = Refusal::none;
  bool reconnecting_ = false;
  bool port_closed_ = false;
  bool ever_connected_ = false;
  std::uint16_t previous_stall_bumpers_ = 0;
  std::int16_t wanted_translation_ = 0;
  std::int16_t wanted_rotation_ = 0;
  std::int16_t sent_translation_ = 0;
  std::int16_t sent_rotation_ = 0;
  bool have_theta0_ = false;
  std::int16_t theta0_raw_ = 0;
  DriveState drive_{};
  SonarReading readings_[kReadingCapacity] = {};
  std::size_t readings_head_ = 0;
  std::size_t readings_tail_ = 0;
  std::uint32_t dropped_readings_ = 0;
  char subclass_[24] = {};
};

}  // namespace safepath::hal::p2os
