// SysTick as the image's clock: the core's 24-bit down-counter on the cpu
// clock, interrupting every reload + 1 counts; its wraps and its counter
// together give the counts since systick_start(). On QEMU's MPS2 boards
// the clock is 25 MHz of virtual time, and with -icount shift=0 one
// instruction is 1 ns of it, so one count is exactly 40 instructions.
#pragma once

#include <cstdint>

namespace safepath::board {

constexpr std::uint32_t kSysTickHz = 25000000;  // QEMU mps2-an385/an386: SysTick's cpu clock
constexpr std::uint32_t kSysTickMaxReload = 0x00FFFFFFu;
constexpr std::uint32_t kInstructionsPerSysTickCount = 40;  // 1 GHz of virtual cpu under -icount shift=0

// Restarts the clock at 0, interrupting every reload + 1 counts
// (reload <= kSysTickMaxReload).
void systick_start(std::uint32_t reload);
// Counts since systick_start().
std::uint64_t systick_counts();
// Interrupts (wraps) since systick_start().
std::uint64_t systick_wraps();
// Microseconds since systick_start() at kSysTickHz, for a reload + 1 that
// is a whole number of microseconds (32-bit divisions only: a 64-bit one
// would link libgcc's 700-byte __udivmoddi4).
std::uint64_t systick_us();

}  // namespace safepath::board
