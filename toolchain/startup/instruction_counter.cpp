#include "toolchain/startup/instruction_counter.h"

namespace safepath::board {
namespace {

struct SysTickRegisters {
  volatile std::uint32_t control;
  volatile std::uint32_t reload;
  volatile std::uint32_t current;
  volatile std::uint32_t calibration;
};
SysTickRegisters& systick() { return *reinterpret_cast<SysTickRegisters*>(0xE000E010u); }

constexpr std::uint32_t kReload = 0x00FFFFFFu;       // 24-bit down-counter
constexpr std::uint32_t kInstructionsPerCount = 40;  // mps2: 25 MHz SysTick clock, 1 GHz virtual cpu
volatile std::uint64_t g_wraps = 0;

}  // namespace

void instruction_counter_start() {
  systick().control = 0;
  systick().reload = kReload;
  systick().current = 0;
  g_wraps = 0;
  systick().control = 0x7u;  // cpu clock, interrupt on wrap, enabled
}

std::uint64_t instructions_elapsed() {
  // Read wraps around the counter so a wrap between the reads is seen.
  std::uint64_t wraps;
  std::uint32_t current;
  do {
    wraps = g_wraps;
    current = systick().current;
  } while (wraps != g_wraps);
  const std::uint64_t counts = wraps * (static_cast<std::uint64_t>(kReload) + 1) + (kReload - current);
  return counts * kInstructionsPerCount;
}

}  // namespace safepath::board

extern "C" void SysTick_Handler() { safepath::board::g_wraps = safepath::board::g_wraps + 1; }
