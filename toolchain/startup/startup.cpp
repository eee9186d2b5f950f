// Reset and fault handling for Cortex-M images: the vector table, .data
// copy and .bss clear, static constructors, then app_main(); its return
// value becomes the run's exit status over semihosting. A fault prints its
// status registers and exits 99, so a crash fails a test instead of hanging.
#include <cstdint>

#include "toolchain/startup/semihosting.h"

extern "C" {
extern std::uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];
extern void (*__preinit_array_start[])();
extern void (*__preinit_array_end[])();
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

int app_main();
void SysTick_Handler();

// Static objects' destructors never run: the image never leaves main.
void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }
void __cxa_pure_virtual() { safepath::board::semihost_exit(98); }
// newlib's math wrappers set errno through this; its own version drags in
// about 1 KiB of reentrancy data.
int* __errno() {
  static int error_number;
  return &error_number;
}
}

#if !defined(__ARM_ARCH_6M__)
namespace {

void write_hex(const char* label, std::uint32_t value) {
  char text[24];
  int n = 0;
  for (const char* p = label; *p != '\0' && n < 10; ++p) text[n++] = *p;
  text[n++] = '0';
  text[n++] = 'x';
  for (int shift = 28; shift >= 0; shift -= 4) text[n++] = "0123456789abcdef"[(value >> shift) & 0xFu];
  text[n++] = '\n';
  text[n] = '\0';
  safepath::board::semihost_write(text);
}

}  // namespace
#endif

extern "C" [[noreturn]] void HardFault_Handler() {
  safepath::board::semihost_write("FAULT: HardFault\n");
#if defined(__ARM_ARCH_6M__)
  // ARMv6-M has no CFSR/HFSR (the addresses are reserved there).
#else
  const std::uint32_t cfsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED28u);
  const std::uint32_t hfsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED2Cu);
  write_hex("CFSR ", cfsr);
  write_hex("HFSR ", hfsr);
#endif
  safepath::board::semihost_exit(99);
}

extern "C" [[noreturn]] void Default_Handler() {
  safepath::board::semihost_write("FAULT: unexpected exception\n");
  safepath::board::semihost_exit(97);
}

// The copy loops must stay loops: memcpy/memset are not usable before .data exists.
extern "C" __attribute__((optimize("no-tree-loop-distribute-patterns"), noreturn)) void Reset_Handler() {
#if defined(__ARM_FP)
  // Hard-float images: enable CP10/CP11 (the FPU) before any VFP instruction.
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u) |= (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
#endif
  const std::uint32_t* source = _sidata;
  for (std::uint32_t* target = _sdata; target < _edata;) *target++ = *source++;
  for (std::uint32_t* target = _sbss; target < _ebss;) *target++ = 0;
  for (auto** f = __preinit_array_start; f < __preinit_array_end; ++f) (**f)();
  for (auto** f = __init_array_start; f < __init_array_end; ++f) (**f)();
  safepath::board::semihost_exit(app_main());
}

// External interrupts the images may wire (weak: an image that does not
// define one gets Unwired_Irq_Handler, which reports and exits). The MPS2
// boards' UART0 receive and transmit lines are interrupts 0 and 1.
extern "C" void Unwired_Irq_Handler() { Default_Handler(); }
extern "C" void Uart0Rx_Handler() __attribute__((weak, alias("Unwired_Irq_Handler")));
extern "C" void Uart0Tx_Handler() __attribute__((weak, alias("Unwired_Irq_Handler")));

using Vector = void (*)();

// The 16 core exceptions, then external interrupts 0 to 31 (QEMU's MPS2
// NVIC has 32 lines).
extern "C" __attribute__((section(".isr_vector"), used)) const Vector g_vector_table[16 + 32] = {
    reinterpret_cast<Vector>(_estack),
    Reset_Handler,
    Default_Handler,  // NMI
    HardFault_Handler,
    HardFault_Handler,  // MemManage (escalates on ARMv6-M)
    HardFault_Handler,  // BusFault
    HardFault_Handler,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Default_Handler,  // SVCall
    Default_Handler,  // DebugMonitor
    nullptr,
    Default_Handler,  // PendSV
    SysTick_Handler,
    Uart0Rx_Handler,  // IRQ 0
    Uart0Tx_Handler,  // IRQ 1
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
};
