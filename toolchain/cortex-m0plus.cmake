# Cortex-M0+ (ARMv6-M, no FPU: float is emulated in libgcc). QEMU 7.2 has no
# M0+ board; ARMv6-M is a subset of ARMv7-M, so the image runs on the
# Cortex-M3 mps2-an385, which also has the RAM a 100 x 100 planner needs
# (the M0 micro:bit has 16 KiB).
set(SAFEPATH_ARM_CPU_FLAGS "-mcpu=cortex-m0plus -mthumb")
set(SAFEPATH_TARGET_NAME cortex-m0plus)
set(SAFEPATH_QEMU_MACHINE mps2-an385)
set(SAFEPATH_BOARD mps2)
# Budgets of the size report (toolchain/size_report.cmake): the part's
# clock and the worst navigator tick allowed, in instructions.
set(SAFEPATH_CLOCK_MHZ 48)
# 64 KiB of flash, enforced since the core has its own elementary functions
# (core/math/elementary.h: newlib's pow, log and trigonometry cost about
# 9 KB here) and the firmware's one-time set-up is built for size
# (gnu::cold in toolchain/firmware/main.cpp), 2026-12-18.
set(SAFEPATH_ENFORCE_FLASH ON)
# 4 M instructions: 83 ms at 48 MHz (one instruction per cycle), a sixth
# of the 0.1 s period left for the rest. Met since the images sweep once
# per decision (2026-12-18), so enforced, with the budget as the ceiling.
set(SAFEPATH_TICK_BUDGET 4000000)
set(SAFEPATH_ENFORCE_TICK_BUDGET ON CACHE BOOL "fail firmware_budgets when the worst navigator tick is over budget")
set(SAFEPATH_TICK_CEILING 4000000)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
