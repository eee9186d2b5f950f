// hal::Clock on CLOCK_MONOTONIC with absolute-deadline sleeps (no drift),
// and a simulated clock that jumps to each deadline (lockstep runs).
#pragma once

#include <time.h>

#include <cerrno>
#include <cstdint>

#include "hal/clock.h"

namespace safepath::posix {

class MonotonicClock final : public hal::Clock {
 public:
  std::uint64_t now_us() override {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<std::uint64_t>(t.tv_sec) * 1000000u + static_cast<std::uint64_t>(t.tv_nsec) / 1000u;
  }
  void wait_until_us(std::uint64_t deadline_us) override {
    timespec t{};
    t.tv_sec = static_cast<time_t>(deadline_us / 1000000u);
    t.tv_nsec = static_cast<long>((deadline_us % 1000000u) * 1000u);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR_VALUE) {
    }
  }

 private:
  static constexpr int EINTR_VALUE = EINTR;
};

class SimulatedClock final : public hal::Clock {
 public:
  std::uint64_t now_us() override { return now_us_; }
  void wait_until_us(std::uint64_t deadline_us) override {
    if (deadline_us > now_us_) now_us_ = deadline_us;
  }

 private:
  std::uint64_t now_us_ = 0;
};

}  // namespace safepath::posix
