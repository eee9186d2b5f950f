#include "toolchain/firmware/text_line.h"

namespace safepath::firmware {

TextLine& TextLine::text(const char* s) {
  while (*s != '\0' && length_ + 1 < kCapacity) chars_[length_++] = *s++;
  chars_[length_] = '\0';
  return *this;
}

TextLine& TextLine::number(std::uint32_t v) {
  char digits[10];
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
  number(x < 0 ? 0u - static_cast<std::uint32_t>(x) : static_cast<std::uint32_t>(x)).text(",");
  if (y < 0) text("-");
  return number(y < 0 ? 0u - static_cast<std::uint32_t>(y) : static_cast<std::uint32_t>(y));
}

TextLine& TextLine::seconds(std::uint64_t us) {
  const std::uint32_t capped = us < 0xFFFFFFFFu - 50000u ? static_cast<std::uint32_t>(us) : 0xFFFFFFFFu - 50000u;
  const std::uint32_t tenths = (capped + 50000u) / 100000u;
  number(tenths / 10).text(".");
  return number(tenths % 10);
}

}  // namespace safepath::firmware
