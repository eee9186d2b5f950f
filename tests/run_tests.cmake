# Builds and runs every test on a fresh Debian 12 machine with only g++ and
# cmake: installs Debian's catch2 and clang-format when missing, then configures, builds
# and tests the `host` preset and the `host-asan` (ASan + UBSan) preset;
# then installs clang and its libFuzzer runtime when missing and runs the
# whole host suite built by Clang (`host-clang`) and each libFuzzer harness
# for SAFEPATH_FUZZ_SECONDS (default 20) from its seed corpus (`fuzz`);
# then installs the Arm cross toolchain and QEMU when missing and does the
# same for the `cortex-m4f` and `cortex-m0plus` presets (firmware image,
# on-target tests under QEMU, heap ban, budgets). When those packages cannot
# be installed the host results stand and the cross part says why it was
# skipped; SAFEPATH_REQUIRE_CROSS=ON (or CI=true) makes that a failure.
#   cmake -P tests/run_tests.cmake
cmake_minimum_required(VERSION 3.25)
get_filename_component(SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " text "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${text}")
  endif()
endfunction()

# Sets `result` to TRUE when every package is installed afterwards, else
# FALSE with `reason` saying why not.
function(try_debian_packages result reason)
  set(${result} FALSE PARENT_SCOPE)
  set(missing "")
  foreach(package IN LISTS ARGN)
    execute_process(COMMAND dpkg-query -W -f=\${Status} ${package} OUTPUT_VARIABLE state ERROR_QUIET)
    if(NOT state MATCHES "install ok installed")
      list(APPEND missing ${package})
    endif()
  endforeach()
  if(NOT missing)
    set(${result} TRUE PARENT_SCOPE)
    return()
  endif()
  set(sudo "")
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT uid STREQUAL "0")
    find_program(SUDO sudo)
    if(NOT SUDO)
      set(${reason} "not root and no sudo to install ${missing}" PARENT_SCOPE)
      return()
    endif()
    set(sudo ${SUDO})
  endif()
  message(STATUS "installing Debian packages: ${missing}")
  execute_process(COMMAND ${sudo} apt-get update -qq RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    execute_process(COMMAND ${sudo} env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends
                            ${missing} RESULT_VARIABLE rc)
  endif()
  if(NOT rc EQUAL 0)
    set(${reason} "apt-get could not install ${missing} (exit ${rc})" PARENT_SCOPE)
    return()
  endif()
  set(${result} TRUE PARENT_SCOPE)
endfunction()

function(ensure_debian_packages)
  try_debian_packages(ready reason ${ARGN})
  if(NOT ready)
    message(FATAL_ERROR "${reason}")
  endif()
endfunction()

# catch2: the test framework; clang-format: the source_format test.
ensure_debian_packages(catch2 clang-format)
foreach(preset host host-asan)
  message(STATUS "==== preset ${preset}")
  run(${CMAKE_COMMAND} --preset ${preset} -DSAFEPATH_REQUIRE_TESTS=ON)
  run(${CMAKE_COMMAND} --build --preset ${preset})
  run(${CMAKE_CTEST_COMMAND} --preset ${preset})
endforeach()

ensure_debian_packages(clang libclang-rt-dev)
message(STATUS "==== preset host-clang")
run(${CMAKE_COMMAND} --preset host-clang -DSAFEPATH_REQUIRE_TESTS=ON)
run(${CMAKE_COMMAND} --build --preset host-clang)
run(${CMAKE_CTEST_COMMAND} --preset host-clang)
if(NOT DEFINED SAFEPATH_FUZZ_SECONDS)
  set(SAFEPATH_FUZZ_SECONDS 20)
endif()
message(STATUS "==== preset fuzz (${SAFEPATH_FUZZ_SECONDS} s per harness)")
run(${CMAKE_COMMAND} --preset fuzz -DSAFEPATH_FUZZ_SECONDS=${SAFEPATH_FUZZ_SECONDS})
run(${CMAKE_COMMAND} --build --preset fuzz)
run(${CMAKE_CTEST_COMMAND} --preset fuzz)

set(require_cross OFF)
if(SAFEPATH_REQUIRE_CROSS OR "$ENV{CI}" STREQUAL "true")
  set(require_cross ON)
endif()
try_debian_packages(cross_ready cross_reason gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev
                    qemu-system-arm)
if(NOT cross_ready)
  if(require_cross)
    message(FATAL_ERROR "cross tests required but impossible: ${cross_reason}")
  endif()
  message(WARNING "host tests passed; cross tests SKIPPED: ${cross_reason}")
  return()
endif()
foreach(preset cortex-m4f cortex-m0plus)
  message(STATUS "==== preset ${preset}")
  run(${CMAKE_COMMAND} --preset ${preset})
  run(${CMAKE_COMMAND} --build --preset ${preset})
  run(${CMAKE_CTEST_COMMAND} --preset ${preset})
  run(${CMAKE_COMMAND} --build --preset ${preset} --target size-report)
endforeach()
message(STATUS "all test presets passed, host and cross")
