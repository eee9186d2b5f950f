# The firmware budgets of a Cortex-M preset, as a table:
#   flash (.text + .data), RAM (.data + .bss), bytes per cell, the stack
#   reserve (stated separately), and the worst navigator tick's instruction
#   count from the on-target test image run under QEMU.
# Run by the `size-report` target and the `firmware_budgets` test:
#   cmake -DCONFIG=<build>/size_report_config.cmake -P toolchain/size_report.cmake
# CONFIG (written at configure time) sets TARGET_NAME, SIZE_TOOL, NM_TOOL,
# FIRMWARE, TARGET_TESTS, EMULATOR (a list), ENFORCE_FLASH, ENFORCE_TICK,
# TICK_BUDGET, TICK_CEILING (a regression ceiling, always enforced),
# CLOCK_MHZ.
cmake_minimum_required(VERSION 3.25)
include("${CONFIG}")

set(kFlashLimit 65536)
set(kRamLimit 131072)
set(kAimBytesPerCell 12)
set(kAimReserve 8192)
set(kPeriodUs 100000)

function(fail message)
  message(FATAL_ERROR "size report (${TARGET_NAME}): ${message}")
endfunction()

# Berkeley format: text (code, read-only data, vectors), data, bss.
execute_process(COMMAND "${SIZE_TOOL}" -B "${FIRMWARE}" OUTPUT_VARIABLE size_text RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  fail("${SIZE_TOOL} failed on ${FIRMWARE}")
endif()
if(NOT size_text MATCHES "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)")
  fail("cannot read the output of ${SIZE_TOOL}: ${size_text}")
endif()
set(text_bytes ${CMAKE_MATCH_1})
set(data_bytes ${CMAKE_MATCH_2})
set(bss_bytes ${CMAKE_MATCH_3})
math(EXPR flash_bytes "${text_bytes} + ${data_bytes}")
math(EXPR ram_bytes "${data_bytes} + ${bss_bytes}")

# The linker script's stack reserve, an absolute symbol.
execute_process(COMMAND "${NM_TOOL}" "${FIRMWARE}" OUTPUT_VARIABLE nm_text RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT nm_text MATCHES "([0-9a-fA-F]+) [aA] _stack_size")
  fail("no _stack_size symbol in ${FIRMWARE}")
endif()
math(EXPR stack_bytes "0x${CMAKE_MATCH_1}" OUTPUT_FORMAT DECIMAL)

# Runs `image` under QEMU; it must exit 0 and print `pattern`, whose first
# group lands in `out_var` and whose whole output in `output_var`.
function(run_image image timeout_s pattern out_var output_var)
  execute_process(COMMAND ${EMULATOR} "${image}" OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc
                  TIMEOUT ${timeout_s})
  if(NOT rc EQUAL 0 OR NOT out MATCHES "${pattern}")
    fail("${image} failed (${rc}); its output:\n${out}${err}")
  endif()
  set(${out_var} ${CMAKE_MATCH_1} PARENT_SCOPE)
  set(${output_var} "${out}" PARENT_SCOPE)
endfunction()

# The firmware states its map size; the test image its worst tick.
run_image("${FIRMWARE}" 60 "firmware_map_cells: ([0-9]+)" cells firmware_out)
run_image("${TARGET_TESTS}" 300 "tick_instructions_max: ([0-9]+)" tick_max tests_out)
if(tests_out MATCHES "firmware_tick_instructions: [0-9]+ over [0-9]+ ticks, median ([0-9]+)")
  set(tick_median ${CMAKE_MATCH_1})
else()
  set(tick_median "?")
endif()

if(tests_out MATCHES "goal_change_instructions: ([0-9]+)")
  set(goal_change ${CMAKE_MATCH_1})
else()
  fail("the test image printed no goal_change_instructions")
endif()
if(tests_out MATCHES "map_edit_instructions: ([0-9]+)")
  set(map_edit ${CMAKE_MATCH_1})
else()
  fail("the test image printed no map_edit_instructions")
endif()
foreach(which tick_parts_worst worst_tick_parts)
  if(tests_out MATCHES "phase ${which}: ([^\n]*)")
    set(${which} "${CMAKE_MATCH_1}")
  else()
    set(${which} "?")
  endif()
endforeach()
if(tests_out MATCHES "worst at tick [0-9]+ \\(([^)]*)\\)")
  set(tick_cause "${CMAKE_MATCH_1}")
else()
  set(tick_cause "?")
endif()

# Bytes per cell beyond the aim's fixed 8 KiB, in hundredths.
math(EXPR per_cell_x100 "(${ram_bytes} - ${kAimReserve}) * 100 / ${cells}")
math(EXPR per_cell_whole "${per_cell_x100} / 100")
math(EXPR per_cell_frac "${per_cell_x100} % 100")
if(per_cell_frac LESS 10)
  set(per_cell_frac "0${per_cell_frac}")
endif()
# Instructions per 0.1 s period at the stated clock, taking one instruction
# per cycle (QEMU counts instructions, not cycles: loads and taken branches
# cost more on silicon).
math(EXPR period_instructions "${CLOCK_MHZ} * ${kPeriodUs}")

set(failures "")
macro(verdict name measured limit enforced out_var)
  if(${measured} LESS_EQUAL ${limit})
    set(${out_var} "ok")
  elseif(${enforced})
    set(${out_var} "OVER (fails)")
    list(APPEND failures "${name}")
  else()
    set(${out_var} "OVER (reported)")
  endif()
endmacro()
verdict("flash" ${flash_bytes} ${kFlashLimit} ${ENFORCE_FLASH} flash_result)
verdict("RAM" ${ram_bytes} ${kRamLimit} ON ram_result)
verdict("bytes per cell" ${per_cell_x100} "${kAimBytesPerCell}00" OFF per_cell_result)
verdict("tick" ${tick_max} ${TICK_BUDGET} ${ENFORCE_TICK} tick_result)
verdict("tick period" ${tick_max} ${period_instructions} OFF period_result)
verdict("tick regression ceiling" ${tick_max} ${TICK_CEILING} ON ceiling_result)
verdict("goal change" ${goal_change} ${TICK_BUDGET} ${ENFORCE_TICK} goal_change_result)
verdict("map edit" ${map_edit} ${TICK_BUDGET} ${ENFORCE_TICK} map_edit_result)

function(row label measured limit result)
  string(LENGTH "${label}" n)
  math(EXPR pad "34 - ${n}")
  string(REPEAT " " ${pad} gap1)
  string(LENGTH "${measured}" n)
  math(EXPR pad "18 - ${n}")
  string(REPEAT " " ${pad} gap2)
  string(LENGTH "${limit}" n)
  math(EXPR pad "18 - ${n}")
  string(REPEAT " " ${pad} gap3)
  message("  ${label}${gap1}${gap2}${measured}${gap3}${limit}  ${result}")
endfunction()

message("safepath firmware budgets, ${TARGET_NAME}: ${FIRMWARE} (${cells} cells)")
row("item" "measured" "budget" "")
row("flash: .text + .data (B)" ${flash_bytes} ${kFlashLimit} "${flash_result}")
row("RAM: .data + .bss (B)" ${ram_bytes} ${kRamLimit} "${ram_result}")
row("  RAM beyond 8 KiB, B per cell" "${per_cell_whole}.${per_cell_frac}" ${kAimBytesPerCell} "${per_cell_result} (aim)")
row("stack reserve, separate (B)" ${stack_bytes} "-" "")
row("navigator tick, worst (instr)" ${tick_max} ${TICK_BUDGET} "${tick_result}")
row("  vs regression ceiling" ${tick_max} ${TICK_CEILING} "${ceiling_result}")
row("navigator tick, median (instr)" ${tick_median} "-" "")
row("worst tick vs 0.1 s at ${CLOCK_MHZ} MHz" ${tick_max} ${period_instructions} "${period_result}")
row("goal change, known office" ${goal_change} ${TICK_BUDGET} "${goal_change_result}")
row("2 m forgotten, known office" ${map_edit} ${TICK_BUDGET} "${map_edit_result}")
message("  the worst tick: ${tick_cause}")
message("  its parts (instr): ${worst_tick_parts}")
message("  each part's worst over the run (instr): ${tick_parts_worst}")
if(failures)
  string(REPLACE ";" ", " failures "${failures}")
  fail("over budget: ${failures}")
endif()
