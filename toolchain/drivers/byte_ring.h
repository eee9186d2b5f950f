// A fixed-capacity byte queue shared by one interrupt handler and the main
// loop, one of them pushing and the other popping: each index is written
// by one side only, so neither needs a lock (aligned 32-bit loads and
// stores are single instructions on every Cortex-M).
#pragma once

#include <cstddef>
#include <cstdint>

namespace safepath::board {

template <std::size_t Capacity>
class ByteRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "a power of two: indices wrap by masking");

 public:
  bool push(std::uint8_t byte) {
    const std::uint32_t head = head_;
    if (head - tail_ >= Capacity) return false;
    bytes_[head & (Capacity - 1)] = byte;
    asm volatile("" ::: "memory");  // the byte is stored before the index that publishes it
    head_ = head + 1;
    return true;
  }
  bool pop(std::uint8_t& byte) {
    const std::uint32_t tail = tail_;
    if (tail == head_) return false;
    byte = bytes_[tail & (Capacity - 1)];
    asm volatile("" ::: "memory");  // the byte is read before its slot is given back
    tail_ = tail + 1;
    return true;
  }
  std::size_t size() const { return static_cast<std::size_t>(head_ - tail_); }
  bool empty() const { return head_ == tail_; }

 private:
  std::uint8_t bytes_[Capacity] = {};
  volatile std::uint32_t head_ = 0;  // written by the producer only
  volatile std::uint32_t tail_ = 0;  // written by the consumer only
};

}  // namespace safepath::board
