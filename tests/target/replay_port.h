// A serial port fed from a recording: the test pushes the bytes the robot
// sent before each tick, and keeps what the firmware writes during it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/serial_port.h"

namespace safepath::target {

class ReplayPort final : public hal::SerialPort {
 public:
  static constexpr std::size_t kReceiveCapacity = 8192;
  static constexpr std::size_t kWrittenCapacity = 1024;

  // false when the receive queue would overflow (the recording is then
  // not what the firmware saw).
  bool feed(const std::uint8_t* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t next = (rx_head_ + 1) % kReceiveCapacity;
      if (next == rx_tail_) return false;
      rx_[rx_head_] = data[i];
      rx_head_ = next;
    }
    return true;
  }
  void clear_written() {
    written_count_ = 0;
    overflowed_ = false;
  }
  const std::uint8_t* written() const { return written_; }
  std::size_t written_count() const { return written_count_; }
  bool written_overflowed() const { return overflowed_; }

  hal::SerialResult read(std::uint8_t* buffer, std::size_t capacity) override {
    std::size_t n = 0;
    while (n < capacity && rx_tail_ != rx_head_) {
      buffer[n++] = rx_[rx_tail_];
      rx_tail_ = (rx_tail_ + 1) % kReceiveCapacity;
    }
    return {hal::SerialStatus::ok, n};
  }
  hal::SerialResult write(const std::uint8_t* data, std::size_t size) override {
    for (std::size_t i = 0; i < size; ++i) {
      if (written_count_ < kWrittenCapacity) {
        written_[written_count_++] = data[i];
      } else {
        overflowed_ = true;
      }
    }
    return {hal::SerialStatus::ok, size};
  }

 private:
  std::uint8_t rx_[kReceiveCapacity] = {};
  std::size_t rx_head_ = 0, rx_tail_ = 0;
  std::uint8_t written_[kWrittenCapacity] = {};
  std::size_t written_count_ = 0;
  bool overflowed_ = false;
};

}  // namespace safepath::target
