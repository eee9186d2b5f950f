// The standard Server Information Packet (types 0x32 / 0x33), decoded and
// encoded. Offsets below are into Packet::data (the byte after the type).
// Layout: the P2OS SIP table (README, "The P2OS link").
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/p2os/commands.h"
#include "hal/p2os/packet.h"

namespace safepath::hal::p2os {

// Readings that fit one SIP next to its fixed fields.
constexpr std::size_t kMaxSipReadings = 32;

struct SipSonarReading {
  std::uint8_t disc;        // 0-based
  std::uint16_t range_raw;  // x range_conv_mm
};

struct Sip {
  bool moving = false;
  std::uint16_t x_raw = 0;  // low 15 bits used, wraps at 32768
  std::uint16_t y_raw = 0;
  std::int16_t theta_raw = 0;  // 4096 per turn
  std::int16_t left_mm_s = 0;
  std::int16_t right_mm_s = 0;
  std::uint8_t battery_decivolts = 0;
  std::uint16_t stall_bumpers = 0;  // bit 0 left stall, 1-7 rear bumpers, 8 right stall, 9-15 front
  std::uint16_t flags = 0;          // bit 0 motors enabled, bits 1-4 sonar arrays on
  std::uint8_t compass = 0;
  std::size_t reading_count = 0;
  SipSonarReading readings[kMaxSipReadings] = {};
};

namespace sip_offset {
constexpr std::size_t kX = 0, kY = 2, kTheta = 4, kLeft = 6, kRight = 8, kBattery = 10, kStall = 11, kControl = 13,
                      kFlags = 15, kCompass = 17, kSonarCount = 18, kReadings = 19;
}  // namespace sip_offset

inline bool decode_sip(const Packet& p, Sip& sip) {
  if (p.type != packet_type::kSipStopped && p.type != packet_type::kSipMoving) return false;
  if (p.size < sip_offset::kReadings) return false;
  const std::size_t count = p.u8(sip_offset::kSonarCount);
  if (count > kMaxSipReadings || p.size < sip_offset::kReadings + 3 * count) return false;
  sip.moving = p.type == packet_type::kSipMoving;
  sip.x_raw = p.u16(sip_offset::kX);
  sip.y_raw = p.u16(sip_offset::kY);
  sip.theta_raw = p.s16(sip_offset::kTheta);
  sip.left_mm_s = p.s16(sip_offset::kLeft);
  sip.right_mm_s = p.s16(sip_offset::kRight);
  sip.battery_decivolts = p.u8(sip_offset::kBattery);
  sip.stall_bumpers = p.u16(sip_offset::kStall);
  sip.flags = p.u16(sip_offset::kFlags);
  sip.compass = p.u8(sip_offset::kCompass);
  sip.reading_count = count;
  for (std::size_t k = 0; k < count; ++k) {
    sip.readings[k].disc = p.u8(sip_offset::kReadings + 3 * k);
    sip.readings[k].range_raw = p.u16(sip_offset::kReadings + 3 * k + 1);
  }
  return true;
}

// The robot side: a P2OS-format SIP (ends after DIGOUT).
inline void encode_sip(const Sip& sip, PacketWriter& w) {
  w.begin(sip.moving ? packet_type::kSipMoving : packet_type::kSipStopped);
  w.u16(sip.x_raw & 0x7FFFu).u16(sip.y_raw & 0x7FFFu).s16(sip.theta_raw);
  w.s16(sip.left_mm_s).s16(sip.right_mm_s).u8(sip.battery_decivolts).u16(sip.stall_bumpers);
  w.u16(0);  // CONTROL: legacy heading setpoint, 0 as AMRISim sends
  w.u16(sip.flags).u8(sip.compass).u8(static_cast<std::uint8_t>(sip.reading_count));
  for (std::size_t k = 0; k < sip.reading_count; ++k) w.u8(sip.readings[k].disc).u16(sip.readings[k].range_raw);
  w.u16(0).u8(0).u8(0).u8(0);  // TIMER/ANPORT, ANALOG, DIGIN, DIGOUT
  w.finish();
}

// Unwraps the 15-bit positions and the heading into a pose that starts at
// (0, 0, 0) with the first SIP, from deltas only (as ARIA does).
class OdometryUnwrapper {
 public:
  // More than this many raw units between two SIPs (100 ms) is faster than
  // any Pioneer drives: it is the jump of an encoder reset (SETO).
  static constexpr std::int32_t kMaxStepUnits = 600;

  void reset() { have_first_ = false; }
  // SETO was sent: restart the pose at 0 now; the first SIP whose raw
  // position lies near the origin is taken as the robot's reset (the robot
  // applies SETO a SIP or two later). A SETO within half a metre of the last
  // reset cannot be told apart from motion and may be taken early.
  void restart_for_encoder_reset() {
    x_units_ = y_units_ = theta_units_ = 0;
    reset_pending_ = true;
  }
  // Accumulates the SIP's motion since the previous one. A step longer than
  // max_step_units or a turn beyond max_turn_units is not motion any
  // robot can make between two SIPs (a glitch, a reboot, a corrupted packet
  // that passed the checksum): it is not accumulated, the pose re-syncs to
  // the new raw values, and update() returns false.
  bool update(const Sip& sip, std::int32_t max_step_units = 0x4000, std::int32_t max_turn_units = 2048) {
    if (!have_first_) {
      have_first_ = true;
      remember(sip);
      return true;
    }
    const std::int32_t dx = wrap15(static_cast<std::int32_t>(sip.x_raw & 0x7FFF) - last_x_);
    const std::int32_t dy = wrap15(static_cast<std::int32_t>(sip.y_raw & 0x7FFF) - last_y_);
    std::int32_t dtheta = static_cast<std::int32_t>(sip.theta_raw) - last_theta_;
    while (dtheta > 2048) dtheta -= 4096;
    while (dtheta < -2048) dtheta += 4096;
    const std::int32_t x15 = signed15(sip.x_raw), y15 = signed15(sip.y_raw);
    const bool near_origin =
        x15 <= kMaxStepUnits && x15 >= -kMaxStepUnits && y15 <= kMaxStepUnits && y15 >= -kMaxStepUnits;
    if (reset_pending_ && near_origin) {
      // The encoders restarted: the raw values now are the motion since.
      reset_pending_ = false;
      x_units_ = x15;
      y_units_ = y15;
      theta_units_ = sip.theta_raw;
      remember(sip);
      return true;
    }
    const std::int64_t step_sq = static_cast<std::int64_t>(dx) * dx + static_cast<std::int64_t>(dy) * dy;
    const bool plausible = step_sq <= static_cast<std::int64_t>(max_step_units) * max_step_units &&
                           dtheta <= max_turn_units && dtheta >= -max_turn_units;
    if (plausible) {
      x_units_ += dx;
      y_units_ += dy;
      theta_units_ += dtheta;
    }
    remember(sip);
    return plausible;
  }
  // Displacement in the frame of the robot's raw encoder axes, raw units.
  std::int64_t x_units() const { return x_units_; }
  std::int64_t y_units() const { return y_units_; }
  std::int64_t theta_units() const { return theta_units_; }

 private:
  void remember(const Sip& sip) {
    last_x_ = sip.x_raw & 0x7FFF;
    last_y_ = sip.y_raw & 0x7FFF;
    last_theta_ = sip.theta_raw;
  }
  static std::int32_t signed15(std::uint16_t raw) {
    const std::int32_t v = raw & 0x7FFF;
    return v >= 0x4000 ? v - 0x8000 : v;
  }
  static std::int32_t wrap15(std::int32_t d) {
    if (d > 0x1000) d -= 0x8000;
    if (d < -0x1000) d += 0x8000;
    return d;
  }
  bool have_first_ = false;
  bool reset_pending_ = false;
  std::int32_t last_x_ = 0;
  std::int32_t last_y_ = 0;
  std::int32_t last_theta_ = 0;
  std::int64_t x_units_ = 0;
  std::int64_t y_units_ = 0;
  std::int64_t theta_units_ = 0;
};

}  // namespace safepath::hal::p2os
