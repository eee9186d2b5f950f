// Reads a fuzzer's bytes as a sequence of small decisions, never past the end.
#pragma once

#include <cstddef>
#include <cstdint>

namespace safepath::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return at_ >= size_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
  // Up to max bytes; returns how many were taken.
  std::size_t take(std::size_t max, const std::uint8_t*& out) {
    const std::size_t n = size_ - at_ < max ? size_ - at_ : max;
    out = data_ + at_;
    at_ += n;
    return n;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// Aborts with a message when an invariant breaks (libFuzzer saves the input).
#define SAFEPATH_FUZZ_CHECK(condition)                                                    \
  do {                                                                                    \
    if (!(condition)) {                                                                   \
      __builtin_printf("invariant broken: %s (%s:%d)\n", #condition, __FILE__, __LINE__); \
      __builtin_trap();                                                                   \
    }                                                                                     \
  } while (0)

}  // namespace safepath::fuzz
