// A UART driver stub with the shape of a real one: a transmit ring the
// interrupt handler would drain into the data register, a receive ring it
// would fill. Here nothing drains or fills them (no robot is attached), so
// the image links exactly the code a board port links.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/serial_port.h"

namespace safepath::firmware {

class UartStub final : public hal::SerialPort {
 public:
  hal::SerialResult read(std::uint8_t* buffer, std::size_t capacity) override {
    std::size_t n = 0;
    while (n < capacity && rx_head_ != rx_tail_) {
      buffer[n++] = rx_[rx_tail_];
      rx_tail_ = (rx_tail_ + 1) % kRing;
    }
    return {hal::SerialStatus::ok, n};
  }
  hal::SerialResult write(const std::uint8_t* data, std::size_t size) override {
    std::size_t n = 0;
    while (n < size && (tx_head_ + 1) % kRing != tx_tail_) {
      tx_[tx_head_] = data[n++];
      tx_head_ = (tx_head_ + 1) % kRing;
    }
    // A full ring drops the rest, as a UART without flow control would.
    return {hal::SerialStatus::ok, n};
  }
  std::size_t bytes_queued() const { return (tx_head_ + kRing - tx_tail_) % kRing; }

 private:
  static constexpr std::size_t kRing = 256;
  std::uint8_t rx_[kRing] = {};
  std::uint8_t tx_[kRing] = {};
  volatile std::size_t rx_head_ = 0, rx_tail_ = 0, tx_head_ = 0, tx_tail_ = 0;
};

}  // namespace safepath::firmware
