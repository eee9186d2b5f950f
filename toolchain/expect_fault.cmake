# Runs the fault probe under QEMU and passes only when the HardFault
# handler reported the fault and ended the run with exit status 99.
#   cmake -DCONFIG=<build>/size_report_config.cmake -DIMAGE=<fault_probe.elf> -P toolchain/expect_fault.cmake
include("${CONFIG}")  # EMULATOR
execute_process(COMMAND ${EMULATOR} "${IMAGE}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 30)
if(NOT rc EQUAL 99)
  message(FATAL_ERROR "fault probe ended with '${rc}', not 99:\n${out}${err}")
endif()
if(NOT out MATCHES "FAULT: HardFault")
  message(FATAL_ERROR "fault probe exited 99 without the fault report:\n${out}${err}")
endif()
message(STATUS "HardFault reported, exit status 99")
