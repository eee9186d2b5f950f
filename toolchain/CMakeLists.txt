# Board support and the firmware image for Cortex-M targets.
set(SAFEPATH_BOARD_DIR ${CMAKE_CURRENT_SOURCE_DIR}/boards CACHE INTERNAL "linker scripts")
set(SAFEPATH_NO_HEAP_OPTIONS "" CACHE INTERNAL "")

# Startup, semihosting and the instruction counter, linked into every image
# as objects (a static library would drop the unreferenced vector table).
add_library(safepath_board OBJECT startup/startup.cpp startup/semihosting.cpp startup/systick_clock.cpp
                                  startup/instruction_counter.cpp)
target_include_directories(safepath_board PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(safepath_board PRIVATE ${SAFEPATH_WARNINGS})

# The heap ban: every allocator entry point is wrapped and no wrapper
# exists, so any new, malloc, std::vector or heap-using library call fails
# the link with "undefined reference to __wrap_<symbol>" naming its caller.
# (32-bit Arm: size_t is unsigned int, mangled j.)
set(SAFEPATH_HEAP_SYMBOLS
    malloc calloc realloc free _malloc_r _calloc_r _realloc_r _free_r memalign _memalign_r aligned_alloc
    posix_memalign _sbrk _sbrk_r sbrk _Znwj _Znaj _ZnwjRKSt9nothrow_t _ZnajRKSt9nothrow_t
    _ZnwjSt11align_val_t _ZnajSt11align_val_t _ZdlPv _ZdaPv _ZdlPvj _ZdaPvj)
list(TRANSFORM SAFEPATH_HEAP_SYMBOLS PREPEND "LINKER:--wrap=" OUTPUT_VARIABLE _no_heap)
set(SAFEPATH_NO_HEAP_OPTIONS "${_no_heap}" CACHE INTERNAL "link options of the heap ban")

# Links `target` as a bare-metal image for the board: startup, linker
# script, heap ban, a map file beside the image.
function(safepath_cortex_image target)
  target_link_libraries(${target} PRIVATE safepath_board safepath_core)
  target_compile_options(${target} PRIVATE ${SAFEPATH_WARNINGS})
  target_link_options(${target} PRIVATE -T ${SAFEPATH_BOARD}.ld -L${SAFEPATH_BOARD_DIR}
                      LINKER:-Map=$<TARGET_FILE_DIR:${target}>/${target}.map ${SAFEPATH_NO_HEAP_OPTIONS})
  set_target_properties(${target} PROPERTIES LINK_DEPENDS "${SAFEPATH_BOARD_DIR}/${SAFEPATH_BOARD}.ld;${SAFEPATH_BOARD_DIR}/sections.ld")
endfunction()

# The product: planner + HIMM + navigator + P2OS client on the board's
# UART0, 100 x 100 cells, in the build folder's top level. It reports its
# ticks against the part's clock and the preset's budget.
add_executable(safepath-firmware firmware/main.cpp firmware/text_line.cpp drivers/cmsdk_uart.cpp)
safepath_cortex_image(safepath-firmware)
target_compile_definitions(safepath-firmware PRIVATE SAFEPATH_PART_CLOCK_MHZ=${SAFEPATH_CLOCK_MHZ}
                                                     SAFEPATH_TICK_BUDGET=${SAFEPATH_TICK_BUDGET})
set_target_properties(safepath-firmware PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME firmware_image_runs COMMAND safepath-firmware)
set_tests_properties(firmware_image_runs PROPERTIES TIMEOUT 60 LABELS target)

# Proof that a crash is reported and fails fast: an image that faults on
# purpose must print the HardFault report and exit 99.
add_executable(fault_probe firmware/fault_probe.cpp)
safepath_cortex_image(fault_probe)
add_test(NAME hard_fault_reported
         COMMAND ${CMAKE_COMMAND} -DCONFIG=${CMAKE_BINARY_DIR}/size_report_config.cmake -DIMAGE=$<TARGET_FILE:fault_probe>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_fault.cmake)
set_tests_properties(hard_fault_reported PROPERTIES TIMEOUT 60 LABELS target)

# Proof that the ban bites: an image that uses std::vector must fail to link.
add_executable(heap_ban_probe EXCLUDE_FROM_ALL firmware/heap_ban_probe.cpp)
safepath_cortex_image(heap_ban_probe)
add_test(NAME heap_ban_link_fails COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -P
                                         ${CMAKE_CURRENT_SOURCE_DIR}/expect_heap_ban.cmake)
set_tests_properties(heap_ban_link_fails PROPERTIES TIMEOUT 120 LABELS target)

# The budgets table (toolchain/size_report.cmake): `cmake --build --preset
# <preset> --target size-report` prints it, the firmware_budgets test fails
# when RAM (or, on the M4F, flash) is over, or the worst tick passes its
# regression ceiling, or its budget where SAFEPATH_ENFORCE_TICK_BUDGET is
# ON (the M4F's toolchain file sets it: the budget is met there; the M0+'s
# is reported only, README, "Budgets").
option(SAFEPATH_ENFORCE_TICK_BUDGET "fail firmware_budgets when the worst navigator tick is over budget" OFF)
string(REPLACE ";" " " _emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/size_report_config.cmake CONTENT
"set(TARGET_NAME ${SAFEPATH_TARGET_NAME})
set(SIZE_TOOL \"${SAFEPATH_ARM_SIZE}\")
set(NM_TOOL \"${SAFEPATH_ARM_NM}\")
set(FIRMWARE \"$<TARGET_FILE:safepath-firmware>\")
set(TARGET_TESTS \"$<TARGET_FILE:safepath_target_tests>\")
separate_arguments(EMULATOR UNIX_COMMAND \"${_emulator}\")
set(ENFORCE_FLASH ${SAFEPATH_ENFORCE_FLASH})
set(ENFORCE_TICK ${SAFEPATH_ENFORCE_TICK_BUDGET})
set(TICK_BUDGET ${SAFEPATH_TICK_BUDGET})
set(TICK_CEILING ${SAFEPATH_TICK_CEILING})
set(CLOCK_MHZ ${SAFEPATH_CLOCK_MHZ})
")
set(_size_report ${CMAKE_COMMAND} -DCONFIG=${CMAKE_BINARY_DIR}/size_report_config.cmake -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/size_report.cmake)
add_custom_target(size-report COMMAND ${_size_report} USES_TERMINAL VERBATIM)
add_dependencies(size-report safepath-firmware safepath_target_tests)
add_test(NAME firmware_budgets COMMAND ${_size_report})
set_tests_properties(firmware_budgets PROPERTIES TIMEOUT 400 LABELS target)

# Firmware in the loop (in_the_loop.sh): the image under QEMU drives the
# host's simulated Pioneer (safepath sim) over its UART. The test runs a
# short round trip through a door and checks the mission, no contact, the
# worst live tick (the budget where it is enforced, else the regression
# ceiling) and the same outcome from the host build of the configuration;
# `run-in-the-loop` drives the bundled office there and back and prints
# the report. Both need the host preset's safepath.
set(SAFEPATH_HOST_SAFEPATH "${PROJECT_SOURCE_DIR}/build/host/bin/safepath" CACHE FILEPATH
    "the host build's safepath, whose simulator the in-the-loop runs use")
if(SAFEPATH_ENFORCE_TICK_BUDGET)
  set(_live_tick_limit ${SAFEPATH_TICK_BUDGET})
else()
  set(_live_tick_limit ${SAFEPATH_TICK_CEILING})
endif()
set(_in_the_loop ${CMAKE_CURRENT_SOURCE_DIR}/in_the_loop.sh --qemu "${SAFEPATH_QEMU_ARM}" --machine ${SAFEPATH_QEMU_MACHINE}
                 --firmware $<TARGET_FILE:safepath-firmware> --safepath ${SAFEPATH_HOST_SAFEPATH} --name ${SAFEPATH_TARGET_NAME}
                 --max-tick ${_live_tick_limit})
add_test(NAME firmware_in_the_loop
         COMMAND ${_in_the_loop} --world ${PROJECT_SOURCE_DIR}/tests/target/worlds/two_rooms.map --start 5,5 --goal 33,24
                 --leg-time 120 --compare-host)
# Real time against the simulator: alone, with room for a loaded machine.
set_tests_properties(firmware_in_the_loop PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE SKIP_RETURN_CODE 77 LABELS target)
add_custom_target(run-in-the-loop COMMAND ${_in_the_loop} --compare-host USES_TERMINAL VERBATIM)
add_dependencies(run-in-the-loop safepath-firmware)
