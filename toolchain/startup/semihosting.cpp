#include "toolchain/startup/semihosting.h"

namespace safepath::board {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysGetCmdline = 0x15;
constexpr std::uint32_t kSysExit = 0x18;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit

std::uint32_t semihost_call(std::uint32_t operation, const void* argument) {
  register std::uint32_t r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt #0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void semihost_write(const char* text) { semihost_call(kSysWrite0, text); }

bool semihost_command_line(char* buffer, std::size_t capacity) {
  if (capacity == 0) return false;
  buffer[0] = '\0';
  // In: the buffer and its size; out: the length written (without the NUL).
  std::uint32_t block[2] = {reinterpret_cast<std::uintptr_t>(buffer), static_cast<std::uint32_t>(capacity)};
  if (semihost_call(kSysGetCmdline, block) != 0) return false;
  if (block[1] >= capacity) return false;
  buffer[block[1]] = '\0';
  return true;
}

void semihost_exit(int code) {
  const std::uint32_t block[2] = {kApplicationExit, static_cast<std::uint32_t>(code)};
  semihost_call(kSysExitExtended, block);
  semihost_call(kSysExit, reinterpret_cast<const void*>(code == 0 ? kApplicationExit : 0x20024u));
  for (;;) {
  }
}

}  // namespace safepath::board
