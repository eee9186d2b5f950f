#include "toolchain/firmware/text_line.h"

namespace safepath::firmware {

TextLine& TextLine::text(const char* s) {
  while (*s != '\0' && length_ + 1 < kCapacity) chars_[length_++] = *s++;
  chars_[length_] = '\0';
  return *this;
}

TextLine& TextLine::number(std::uint64_t v) {
  char digits[20];
  std::size_t count = 0;
  do {
    digits[count++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0 && count < sizeof digits);
  while (count > 0 && length_ + 1 < kCapacity) chars_[length_++] = digits[--count];
  chars_[length_] = '\0';
  return *this;
}

TextLine& TextLine::pair(std::int32_t x, std::int32_t y) {
  if (x < 0) text("-");
  number(static_cast<std::uint64_t>(x < 0 ? -static_cast<std::int64_t>(x) : x)).text(",");
  if (y < 0) text("-");
  return number(static_cast<std::uint64_t>(y < 0 ? -static_cast<std::int64_t>(y) : y));
}

TextLine& TextLine::seconds(std::uint64_t us) {
  const std::uint64_t tenths = (us + 50000) / 100000;
  number(tenths / 10).text(".");
  return number(tenths % 10);
}

}  // namespace safepath::firmware
