// One line of console text built without printf (newlib's formatting of
// numbers can reach malloc, which the heap ban refuses): fixed capacity,
// silently cut at the end. Out of line: the images call it from many
// places, and flash is the M4F's tightest budget.
#pragma once

#include <cstddef>
#include <cstdint>

namespace safepath::firmware {

class TextLine {
 public:
  static constexpr std::size_t kCapacity = 192;

  TextLine& text(const char* s);
  TextLine& number(std::uint32_t v);
  // x,y
  TextLine& pair(std::int32_t x, std::int32_t y);
  // Microseconds as seconds with one decimal (up to 71 minutes; more reads
  // as that).
  TextLine& seconds(std::uint64_t us);
  const char* c_str() const { return chars_; }

 private:
  char chars_[kCapacity] = {};
  std::size_t length_ = 0;
};

}  // namespace safepath::firmware
