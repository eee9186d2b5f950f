# Shared part of the arm-none-eabi toolchain files. The per-core files set
# SAFEPATH_ARM_CPU_FLAGS, SAFEPATH_QEMU_MACHINE and SAFEPATH_BOARD, then
# include this one. How the images are built and run: README, "Microcontrollers".
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# newlib's exit() needs _exit, so a test executable cannot link at configure time.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# The CPU flags go on the compile and the link line: they select the multilib.
set(CMAKE_C_FLAGS_INIT "${SAFEPATH_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${SAFEPATH_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-unwind-tables -fno-asynchronous-unwind-tables -fno-math-errno")
# No libstdc++.a is installed (Debian's 315 MB package is not needed): the
# core uses header-only parts of the library, so link libc, libm and libgcc
# only; a throwing library call then fails to link, which the core wants.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${SAFEPATH_ARM_CPU_FLAGS} -nostartfiles -nodefaultlibs -Wl,--gc-sections -Wl,--start-group -lc -lm -lgcc -Wl,--end-group")
set(CMAKE_CXX_STANDARD_LIBRARIES "-Wl,--start-group -lc -lm -lgcc -Wl,--end-group")
set(CMAKE_EXECUTABLE_SUFFIX_CXX .elf)
set(CMAKE_EXECUTABLE_SUFFIX_C .elf)

find_program(SAFEPATH_ARM_SIZE arm-none-eabi-size)
find_program(SAFEPATH_ARM_NM arm-none-eabi-nm)
find_program(SAFEPATH_QEMU_ARM qemu-system-arm)

# CTest prepends this to every test whose command is a target: the image
# path comes last, after -kernel. -icount shift=0 makes one instruction one
# nanosecond of virtual time, so SysTick counts instructions repeatably.
if(SAFEPATH_QEMU_ARM)
  set(CMAKE_CROSSCOMPILING_EMULATOR
      ${SAFEPATH_QEMU_ARM} -M ${SAFEPATH_QEMU_MACHINE} -display none -monitor none -serial none
      -chardev stdio,id=sh0 -semihosting-config enable=on,target=native,chardev=sh0 -icount shift=0 -kernel)
endif()

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
