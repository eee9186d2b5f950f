// Two byte queues joined as a serial link, for tests: what one end writes
// the other reads.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>

#include "hal/serial_port.h"

namespace safepath::posix {

class MemorySerialEnd final : public hal::SerialPort {
 public:
  MemorySerialEnd(std::shared_ptr<std::deque<std::uint8_t>> in, std::shared_ptr<std::deque<std::uint8_t>> out)
      : in_(std::move(in)), out_(std::move(out)) {}
  hal::SerialResult read(std::uint8_t* buffer, std::size_t capacity) override {
    std::size_t n = 0;
    while (n < capacity && !in_->empty()) {
      buffer[n++] = in_->front();
      in_->pop_front();
    }
    return {hal::SerialStatus::ok, n};
  }
  hal::SerialResult write(const std::uint8_t* data, std::size_t size) override {
    out_->insert(out_->end(), data, data + size);
    return {hal::SerialStatus::ok, size};
  }

 private:
  std::shared_ptr<std::deque<std::uint8_t>> in_;
  std::shared_ptr<std::deque<std::uint8_t>> out_;
};

struct MemorySerialPair {
  std::shared_ptr<std::deque<std::uint8_t>> a_to_b = std::make_shared<std::deque<std::uint8_t>>();
  std::shared_ptr<std::deque<std::uint8_t>> b_to_a = std::make_shared<std::deque<std::uint8_t>>();
  MemorySerialEnd a{b_to_a, a_to_b};
  MemorySerialEnd b{a_to_b, b_to_a};
};

}  // namespace safepath::posix
