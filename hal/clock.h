// Monotonic time for the control loop; the core never reads a clock itself,
// the loop passes time in.
#pragma once

#include <cstdint>

namespace safepath::hal {

class Clock {
 public:
  Clock() = default;
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;

  // Microseconds since an arbitrary start, never decreasing.
  virtual std::uint64_t now_us() = 0;
  // Returns at (or, if late, right after) the absolute deadline.
  virtual void wait_until_us(std::uint64_t deadline_us) = 0;

 protected:
  // Not virtual: implementations are never deleted through the interface,
  // and a virtual destructor would make every image link operator delete.
  ~Clock() = default;
};

}  // namespace safepath::hal
