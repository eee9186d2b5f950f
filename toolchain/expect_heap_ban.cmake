# Builds the heap-ban probe and passes only when its link fails because of
# the ban (an undefined __wrap__Znwj), not for any other reason.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target heap_ban_probe
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(result EQUAL 0)
  message(FATAL_ERROR "heap_ban_probe linked: the heap ban is not in force")
endif()
if(NOT output MATCHES "undefined reference to `__wrap__Znwj'")
  message(FATAL_ERROR "heap_ban_probe failed, but not at the heap ban:\n${output}")
endif()
message(STATUS "heap ban in force: ${CMAKE_MATCH_0}")
