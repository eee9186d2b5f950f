// Range readings from the robot's sonar ring.
#pragma once

#include <cstddef>
#include <cstdint>

namespace safepath::hal {

struct SonarReading {
  std::uint8_t disc = 0;      // 0-based disc number (0-15 on a Pioneer 2-DX)
  std::uint16_t range_mm = 0;
  std::uint64_t time_us = 0;  // when the reading arrived
  bool valid = false;         // false: no echo decoded (range meaningless)
};

enum class SonarStatus : unsigned char {
  ok,
  no_data,        // connected, nothing new yet
  not_connected,  // the robot link is down
};

// Mounting of one disc in the robot frame (x forward, y left).
struct SonarMount {
  std::int16_t x_mm;
  std::int16_t y_mm;
  std::int16_t heading_deg;  // counter-clockwise from forward
};

class Sonar {
 public:
  Sonar() = default;
  Sonar(const Sonar&) = delete;
  Sonar& operator=(const Sonar&) = delete;
  virtual ~Sonar() = default;

  // Copies the readings that arrived since the last call (at most capacity).
  [[nodiscard]] virtual SonarStatus take_readings(SonarReading* out, std::size_t capacity, std::size_t& count) = 0;
  virtual std::size_t disc_count() const = 0;
  virtual SonarMount mount(std::size_t disc) const = 0;
};

}  // namespace safepath::hal
