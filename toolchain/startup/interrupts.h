// The few Cortex-M interrupt controls the images need (ARMv6-M and ARMv7-M
// alike): the NVIC's enable bits, masking for short critical sections, and
// sleeping until the next interrupt.
#pragma once

#include <cstdint>

namespace safepath::board {

inline void enable_irq(std::uint32_t irq) {
  // NVIC_ISER: write-one-to-set, one bit per external interrupt.
  reinterpret_cast<volatile std::uint32_t*>(0xE000E100u)[irq / 32] = 1u << (irq % 32);
}

// Masks interrupts (PRIMASK) and returns whether they were masked before.
inline bool mask_interrupts() {
  std::uint32_t primask;
  asm volatile("mrs %0, primask\n\tcpsid i" : "=r"(primask)::"memory");
  return (primask & 1u) != 0;
}
inline void restore_interrupts(bool were_masked) {
  if (!were_masked) asm volatile("cpsie i" ::: "memory");
}

// Sleeps until an interrupt (SysTick, a UART byte) is pending.
inline void wait_for_interrupt() { asm volatile("wfi" ::: "memory"); }

}  // namespace safepath::board
