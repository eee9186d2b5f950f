find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(safepath_tests
  test_main.cpp
  core/test_ext_float.cpp
  core/test_distance_transform.cpp
  core/test_cdt.cpp
  core/test_hnn_params.cpp
  core/test_hnn_field.cpp
  core/test_planner_properties.cpp
  core/test_movingai.cpp
)
target_compile_definitions(safepath_tests PRIVATE SAFEPATH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(safepath_tests PRIVATE safepath_posix Catch2::Catch2)
target_compile_options(safepath_tests PRIVATE ${SAFEPATH_WARNINGS})
catch_discover_tests(safepath_tests)
