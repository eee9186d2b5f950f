# Every C++ source is formatted as .clang-format says (clang-format applied
# once to the whole tree; this keeps it so). Generated data is not checked.
# Skips (exit 77) when clang-format is missing, unless REQUIRE is ON.
#   cmake -DSOURCE_DIR=... -DCLANG_FORMAT=... [-DREQUIRE=ON] -P tests/check_format.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT CLANG_FORMAT OR NOT EXISTS "${CLANG_FORMAT}")
  if(REQUIRE)
    message(FATAL_ERROR "clang-format not found: install Debian's clang-format (cmake -P tests/run_tests.cmake does)")
  endif()
  message(STATUS "SKIP: clang-format not found (Debian's clang-format)")
  cmake_language(EXIT 77)
endif()
file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/core/*.h" "${SOURCE_DIR}/hal/*.h"
     "${SOURCE_DIR}/port_posix/*.h" "${SOURCE_DIR}/port_posix/*.cpp" "${SOURCE_DIR}/tests/*.h" "${SOURCE_DIR}/tests/*.cpp"
     "${SOURCE_DIR}/toolchain/*.h" "${SOURCE_DIR}/toolchain/*.cpp")
list(FILTER sources EXCLUDE REGEX "^tests/target/data/|^tests/data/")
set(unformatted "")
foreach(source IN LISTS sources)
  execute_process(COMMAND "${CLANG_FORMAT}" --dry-run --Werror "${source}" WORKING_DIRECTORY "${SOURCE_DIR}"
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    list(APPEND unformatted "${source}")
  endif()
endforeach()
list(LENGTH sources count)
if(unformatted)
  string(REPLACE ";" "\n  " unformatted "${unformatted}")
  message(FATAL_ERROR "not formatted as .clang-format says (clang-format -i FILE):\n  ${unformatted}")
endif()
message(STATUS "${count} sources formatted as .clang-format says")
