#include "toolchain/startup/instruction_counter.h"

#include "toolchain/startup/systick_clock.h"

namespace safepath::board {

void instruction_counter_start() { systick_start(kSysTickMaxReload); }

std::uint64_t instructions_elapsed() { return systick_counts() * kInstructionsPerSysTickCount; }

}  // namespace safepath::board
