# Cortex-M4F, hard float (an STM32F4-class part), run on QEMU's mps2-an386.
set(SAFEPATH_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(SAFEPATH_TARGET_NAME cortex-m4f)
set(SAFEPATH_QEMU_MACHINE mps2-an386)
set(SAFEPATH_BOARD mps2)
# Budgets of the size report (toolchain/size_report.cmake): the part's
# clock and the worst navigator tick allowed, in instructions.
set(SAFEPATH_CLOCK_MHZ 168)
set(SAFEPATH_ENFORCE_FLASH ON)  # 64 KiB
set(SAFEPATH_TICK_BUDGET 2000000)
# Met since the paged-float potential (the budgets table has the figure), so
# enforced. The regression ceiling, enforced too, is the 1.5 M the worst
# tick has met since the images sweep once per decision (2026-12-18):
# QEMU's counts are exact, so any growth past it is a real regression.
set(SAFEPATH_ENFORCE_TICK_BUDGET ON CACHE BOOL "fail firmware_budgets when the worst navigator tick is over budget")
set(SAFEPATH_TICK_CEILING 1500000)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
