# Guard for the freestanding rule, run as the host test
# core_includes_freestanding:
#  1. every standard header that core/, hal/ and the firmware headers
#     include directly is on the list below (headers that need no OS, no
#     heap and no exceptions);
#  2. the translation unit that includes every core and hal header
#     (freestanding_check.cpp) pulls in none of the hosted headers below,
#     transitively (the compiler's -M list);
#  3. the layers include only downwards: core/math/ nothing, core/plan/
#     only core/math/, core/nav/ only core/plan/ and core/math/, hal/ only
#     core/nav/robot_data.h and core/math/ of the core, core/app/ anything
#     of core/ and hal/.
# So an `#include <iostream>` or <vector> fails on the host build first.
#   cmake -DSOURCE_DIR=... -DCXX=... -P tests/core/check_freestanding_includes.cmake
cmake_minimum_required(VERSION 3.25)
set(allowed cstddef cstdint cmath cstring climits cfloat limits type_traits utility)
set(hosted iostream istream ostream fstream sstream iomanip string vector deque list map set unordered_map
           memory functional thread mutex chrono exception stdexcept typeinfo locale regex)

set(problems "")
file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/core/*" "${SOURCE_DIR}/hal/*"
     "${SOURCE_DIR}/toolchain/firmware/*.h" "${SOURCE_DIR}/toolchain/startup/*")
foreach(source IN LISTS sources)
  file(STRINGS "${SOURCE_DIR}/${source}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*<")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*<([^>]+)>.*" "\\1" header "${line}")
    if(NOT header IN_LIST allowed)
      list(APPEND problems "${source} includes <${header}>, which is not on the freestanding list")
    endif()
  endforeach()
endforeach()

# Project includes per layer: the folders a file in each may include from.
set(layer_core/math core/math)
set(layer_core/plan core/math core/plan)
set(layer_core/nav core/math core/plan core/nav)
set(layer_hal hal core/math core/nav/robot_data.h)
set(layer_core/app core/math core/plan core/nav core/app hal)
foreach(source IN LISTS sources)
  string(REGEX MATCH "^(core/math|core/plan|core/nav|core/app|hal)/" layer "${source}")
  if(NOT layer)
    continue()
  endif()
  string(REGEX REPLACE "/$" "" layer "${layer}")
  file(STRINGS "${SOURCE_DIR}/${source}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*" "\\1" header "${line}")
    set(allowed_here FALSE)
    foreach(prefix IN LISTS layer_${layer})
      string(FIND "${header}" "${prefix}" at)
      if(at EQUAL 0)
        set(allowed_here TRUE)
      endif()
    endforeach()
    if(NOT allowed_here)
      list(APPEND problems "${source} includes \"${header}\", above its layer ${layer}/")
    endif()
  endforeach()
endforeach()

execute_process(COMMAND "${CXX}" -std=c++17 -I "${SOURCE_DIR}" -M "${SOURCE_DIR}/tests/core/freestanding_check.cpp"
                OUTPUT_VARIABLE dependencies RESULT_VARIABLE rc ERROR_VARIABLE errors)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cannot list the headers of freestanding_check.cpp: ${errors}")
endif()
foreach(header IN LISTS hosted)
  if(dependencies MATCHES "/${header}[ \t\r\n\\\\]")
    list(APPEND problems "freestanding_check.cpp pulls in the hosted header <${header}>")
  endif()
endforeach()

if(problems)
  string(REPLACE ";" "\n  " problems "${problems}")
  message(FATAL_ERROR "core/hal are not freestanding:\n  ${problems}")
endif()
list(LENGTH sources count)
message(STATUS "${count} core, hal and firmware files include only freestanding headers")
