#include "toolchain/startup/systick_clock.h"

namespace safepath::board {
namespace {

struct SysTickRegisters {
  volatile std::uint32_t control;
  volatile std::uint32_t reload;
  volatile std::uint32_t current;
  volatile std::uint32_t calibration;
};
SysTickRegisters& systick() { return *reinterpret_cast<SysTickRegisters*>(0xE000E010u); }

volatile std::uint32_t g_reload = kSysTickMaxReload;
volatile std::uint64_t g_wraps = 0;

}  // namespace

void systick_start(std::uint32_t reload) {
  systick().control = 0;
  g_reload = reload <= kSysTickMaxReload ? reload : kSysTickMaxReload;
  systick().reload = g_reload;
  systick().current = 0;
  g_wraps = 0;
  systick().control = 0x7u;  // cpu clock, interrupt on wrap, enabled
}

std::uint64_t systick_wraps() { return g_wraps; }

namespace {
std::uint32_t systick_pending() {
  // ICSR.PENDSTSET: the counter has wrapped and the handler has not run yet.
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000ED04u) & (1u << 26);
}
}  // namespace

// The wraps and the counter of one moment. A wrap reloads the counter
// before its handler counts it (the handler may wait for the end of an
// instruction block, or for interrupts to be unmasked): a counter read
// while the wrap is pending belongs to the next period. Read the pending
// flag around the counter and the wraps around both, so a wrap or a
// handler between the reads is seen; retry then (a wrap takes reload + 1
// counts, so twice in a row is the most).
void read_clock(std::uint64_t& wraps, std::uint32_t& current) {
  std::uint32_t pending = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    wraps = g_wraps;
    pending = systick_pending();
    current = systick().current;
    if (systick_pending() == pending && g_wraps == wraps) break;
  }
  if (pending != 0) ++wraps;
}

std::uint64_t systick_counts() {
  std::uint64_t wraps = 0;
  std::uint32_t current = 0;
  read_clock(wraps, current);
  const std::uint32_t reload = g_reload;
  return wraps * (static_cast<std::uint64_t>(reload) + 1) + (reload - current);
}

std::uint64_t systick_us() {
  constexpr std::uint32_t kCountsPerUs = kSysTickHz / 1000000;
  std::uint64_t wraps = 0;
  std::uint32_t current = 0;
  read_clock(wraps, current);
  const std::uint32_t reload = g_reload;
  const std::uint32_t period_us = (reload + 1) / kCountsPerUs;
  return wraps * period_us + (reload - current) / kCountsPerUs;
}

}  // namespace safepath::board

extern "C" void SysTick_Handler() { safepath::board::g_wraps = safepath::board::g_wraps + 1; }
