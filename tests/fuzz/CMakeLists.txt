# libFuzzer harnesses (Clang only: the `fuzz` preset builds everything with
# -fsanitize=fuzzer-no-link,address,undefined). Each has a seed corpus in
# corpus/<name>/; `ctest --preset fuzz` runs each for SAFEPATH_FUZZ_SECONDS
# (default 30) and fails on a crash, a sanitizer report or a broken
# invariant. A longer run: build/fuzz/bin/fuzz_client -max_total_time=3600
# tests/fuzz/corpus/fuzz_client (add a scratch directory first to keep what
# it finds out of the repository).
set(SAFEPATH_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz harness runs under ctest")
foreach(harness fuzz_packet_parser fuzz_client fuzz_sim fuzz_firmware_tick fuzz_map_loader fuzz_mission)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE safepath_posix)
  target_compile_options(${harness} PRIVATE ${SAFEPATH_WARNINGS})
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/found/${harness})
  file(MAKE_DIRECTORY ${scratch})
  add_test(NAME fuzz.${harness}
           COMMAND ${harness} -max_total_time=${SAFEPATH_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                   ${scratch} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness})
  set_tests_properties(fuzz.${harness} PROPERTIES TIMEOUT 600 LABELS fuzz)
endforeach()
