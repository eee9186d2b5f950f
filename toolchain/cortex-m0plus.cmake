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
set(SAFEPATH_ENFORCE_FLASH OFF)  # the 64 KiB flash budget is the M4F part's
set(SAFEPATH_TICK_BUDGET 4800000)
# Not met: reported, not enforced. The regression ceiling, enforced, sits
# a few per cent above the worst tick of the recorded run (the budgets
# table, size-report, has today's figure); QEMU's instruction counts are
# exact, so any growth past it is a real regression.
set(SAFEPATH_ENFORCE_TICK_BUDGET OFF CACHE BOOL "fail firmware_budgets when the worst navigator tick is over budget")
set(SAFEPATH_TICK_CEILING 6400000)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
