// Instruction counts from SysTick (systick_clock.h). DWT's cycle counter
// does not run under QEMU; SysTick does, and with -icount shift=0 one of
// its counts is exactly 40 instructions on the MPS2 boards: counts are
// repeatable to 40 instructions. On real hardware the same code counts
// cpu cycles.
#pragma once

#include <cstdint>

namespace safepath::board {

void instruction_counter_start();
// Instructions (QEMU -icount shift=0) since instruction_counter_start().
std::uint64_t instructions_elapsed();

}  // namespace safepath::board
