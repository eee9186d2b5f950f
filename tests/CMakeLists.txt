find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(safepath_tests
  test_main.cpp
  core/test_ext_float.cpp
)
target_link_libraries(safepath_tests PRIVATE safepath_posix Catch2::Catch2)
target_compile_options(safepath_tests PRIVATE ${SAFEPATH_WARNINGS})
catch_discover_tests(safepath_tests)
