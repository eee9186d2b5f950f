// Range readings from the robot's sonar ring.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/nav/robot_data.h"

namespace safepath::hal {

using SonarReading = safepath::SonarReading;
using SonarMount = safepath::SonarMount;

enum class SonarStatus : unsigned char {
  ok,
  no_data,        // connected, nothing since the last call
  not_connected,  // the robot link is down
};

class Sonar {
 public:
  Sonar() = default;
  Sonar(const Sonar&) = delete;
  Sonar& operator=(const Sonar&) = delete;

  // Copies the readings that arrived since the last call (at most capacity).
  [[nodiscard]] virtual SonarStatus take_readings(SonarReading* out, std::size_t capacity, std::size_t& count) = 0;
  virtual std::size_t disc_count() const = 0;
  // The discs' mounting, disc_count() entries indexed by disc number; the
  // table lives as long as the sonar (the loop keeps the pointer).
  virtual const SonarMount* mounts() const = 0;

 protected:
  // Not virtual: implementations are never deleted through the interface,
  // and a virtual destructor would make every image link operator delete.
  ~Sonar() = default;
};

}  // namespace safepath::hal
