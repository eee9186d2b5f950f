# The on-target test image: runs the real core under QEMU (see
# target_tests.cpp) with golden data recorded by the host build.
add_executable(safepath_target_tests target_tests.cpp)
safepath_cortex_image(safepath_target_tests)
add_test(NAME target_tests COMMAND safepath_target_tests)
set_tests_properties(target_tests PROPERTIES TIMEOUT 300 LABELS target)
