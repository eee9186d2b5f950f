// P2OS command numbers (client -> robot) and packet types (robot -> client).
// Numbers: README, "The P2OS link".
#pragma once

#include <cstdint>

namespace safepath::hal::p2os {

namespace command {
constexpr std::uint8_t kPulse = 0;  // SYNC0 before OPEN
constexpr std::uint8_t kOpen = 1;   // SYNC1 before OPEN
constexpr std::uint8_t kClose = 2;  // SYNC2 when bare and not open
constexpr std::uint8_t kPolling = 3;
constexpr std::uint8_t kEnable = 4;
constexpr std::uint8_t kSetA = 5;
constexpr std::uint8_t kSetV = 6;
constexpr std::uint8_t kSetO = 7;
constexpr std::uint8_t kMove = 8;
constexpr std::uint8_t kRotate = 9;
constexpr std::uint8_t kSetRV = 10;
constexpr std::uint8_t kVel = 11;
constexpr std::uint8_t kHead = 12;
constexpr std::uint8_t kDHead = 13;
constexpr std::uint8_t kConfig = 18;
constexpr std::uint8_t kEncoder = 19;
constexpr std::uint8_t kRVel = 21;
constexpr std::uint8_t kDCHead = 22;
constexpr std::uint8_t kSetRA = 23;
constexpr std::uint8_t kSonar = 28;
constexpr std::uint8_t kStop = 29;
constexpr std::uint8_t kVel2 = 32;
constexpr std::uint8_t kHostBaud = 50;
constexpr std::uint8_t kEStop = 55;
constexpr std::uint8_t kBatteryInfo = 62;  // ARIA sends it at connect: ignore (not SRISim's "exit")
constexpr std::uint8_t kSoundTog = 92;
}  // namespace command

// Whether a client command can set the robot moving: a non-zero speed
// (VEL, RVEL, ROTATE, VEL2) or any position command (MOVE, HEAD, DHEAD,
// DCHEAD). A stop, a zero speed and everything else cannot.
constexpr bool is_motion_command(std::uint8_t type, bool has_argument, std::int32_t argument) {
  if (type == command::kMove || type == command::kHead || type == command::kDHead || type == command::kDCHead)
    return true;
  const bool speed =
      type == command::kVel || type == command::kRVel || type == command::kRotate || type == command::kVel2;
  return speed && has_argument && argument != 0;
}

namespace packet_type {
constexpr std::uint8_t kSync0 = 0;
constexpr std::uint8_t kSync1 = 1;
constexpr std::uint8_t kSync2 = 2;
constexpr std::uint8_t kConfig = 0x20;
constexpr std::uint8_t kSipStopped = 0x32;
constexpr std::uint8_t kSipMoving = 0x33;
constexpr std::uint8_t kEncoder = 0x90;
}  // namespace packet_type

}  // namespace safepath::hal::p2os
