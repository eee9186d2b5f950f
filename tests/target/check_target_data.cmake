# Re-records the on-target golden data and compares it with the committed
# files: the target tests check the core against what the host computes
# now, not against a stale recording.
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${RECORDER} ${OUT} RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the recorder failed (${result})")
endif()
foreach(name worlds.h fixed_point/recorded_run.h fpu/recorded_run.h fixed_point/planner_cases.h fpu/planner_cases.h)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${name} ${COMMITTED}/${name} RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "tests/target/data/${name} is not what the host computes now; if the change is intended, "
                        "re-record with: cmake --build --preset host --target record-target-data")
  endif()
endforeach()
