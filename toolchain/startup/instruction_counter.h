// Instruction counts from SysTick. DWT's cycle counter does not run under
// QEMU; SysTick does, and with -icount shift=0 QEMU advances it by exactly
// one cpu-clock count per instruction / 40 on the MPS2 boards (25 MHz clock,
// 1 ns per instruction): counts are repeatable to 40 instructions. On real
// hardware the same code counts cpu cycles.
#pragma once

#include <cstdint>

namespace safepath::board {

void instruction_counter_start();
// Instructions (QEMU -icount shift=0) since instruction_counter_start().
std::uint64_t instructions_elapsed();

}  // namespace safepath::board
