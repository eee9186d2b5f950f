cmake_minimum_required(VERSION 3.25)
project(safepath VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SAFEPATH_BUILD_TESTS "Build the host test suite (needs Debian's catch2)" ON)
option(SAFEPATH_REQUIRE_TESTS "Fail configuration when Catch2 is missing" OFF)
option(SAFEPATH_SANITIZE "Build with ASan and UBSan" OFF)
option(SAFEPATH_FUZZ "Build the libFuzzer harnesses (Clang; the fuzz preset)" OFF)

# Host builds use the compiler's default instruction set, so a binary or a
# library built here runs on any x86-64; with GCC the planner's hot loops
# carry an AVX2 clone that the loader picks where the CPU has it (the
# sweep's four-lane integer min/max need SSE4.1 and the map passes
# vectorise wider with AVX2). -DSAFEPATH_HOST_ARCH=native (the host-native
# preset) builds everything for the machine's own instead.
# Results are bit-identical whatever the choice (-ffp-contract=off, fixed
# lane order).
if(NOT CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(SAFEPATH_HOST_ARCH "" CACHE STRING "-march for host builds (empty: compiler default; native for benchmarks)")
  if(SAFEPATH_HOST_ARCH)
    add_compile_options(-march=${SAFEPATH_HOST_ARCH})
  else()
    # The planner's hot loops also get an AVX2 clone, picked at load time
    # (core/plan/host_clones.h).
    add_compile_definitions(SAFEPATH_HOST_CLONES=1)
  endif()
endif()

# No floating-point contraction anywhere (GCC's ISO mode already does
# this; Clang 14 contracts within expressions by default): the generated
# worlds, the simulator and the planner give the same numbers with either
# compiler.
add_compile_options(-ffp-contract=off)

set(SAFEPATH_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wshadow -Wconversion -Wno-sign-conversion)
if(SAFEPATH_SANITIZE)
  # GCC 12 reports false -Wmaybe-uninitialized in libstdc++ (std::function
  # inside <regex>, pulled in by Catch2) when ASan instruments it.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

# core/ and hal/: header-only, freestanding C++17 (no heap, exceptions, RTTI, OS).
# A consumer gets the include path and -ffp-contract=off (the same numbers
# with any compiler), not our warning set: each of our targets adds
# SAFEPATH_WARNINGS itself.
add_library(safepath_core INTERFACE)
target_include_directories(safepath_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(safepath_core INTERFACE -ffp-contract=off)

# Cortex-M builds (toolchain/cortex-*.cmake): the firmware image, the
# on-target test image run under QEMU, and the budgets. Nothing of the
# POSIX port or the host tests.
if(CMAKE_CROSSCOMPILING)
  enable_language(C)
  include(CTest)
  add_subdirectory(toolchain)
  add_subdirectory(tests/target)
  return()
endif()

# Guard: every core header compiles without exceptions or RTTI, on the host
# too, so a stray include fails here before it fails on a target.
add_library(safepath_core_freestanding_check STATIC tests/core/freestanding_check.cpp)
target_link_libraries(safepath_core_freestanding_check PRIVATE safepath_core)
target_compile_options(safepath_core_freestanding_check PRIVATE ${SAFEPATH_WARNINGS} -fno-exceptions -fno-rtti)

add_subdirectory(port_posix)

if(SAFEPATH_FUZZ)
  include(CTest)
  add_subdirectory(tests/fuzz)
endif()

if(SAFEPATH_BUILD_TESTS)
  # Catch2 v3 where the distribution has it, else v2 (Debian 12):
  # tests/support/catch.h includes whichever was found.
  find_package(Catch2 3 QUIET)
  if(NOT Catch2_FOUND)
    find_package(Catch2 2 QUIET)
  endif()
  if(Catch2_FOUND)
    message(STATUS "Catch2 ${Catch2_VERSION}")
    include(CTest)
    include(Catch)
    add_subdirectory(tests)
  elseif(SAFEPATH_REQUIRE_TESTS)
    message(FATAL_ERROR "Catch2 (v2 or v3) not found: install Debian's catch2 (cmake -P tests/run_tests.cmake does)")
  else()
    message(WARNING "Catch2 (v2 or v3) not found: tests are not built (cmake -P tests/run_tests.cmake installs it)")
  endif()
endif()
