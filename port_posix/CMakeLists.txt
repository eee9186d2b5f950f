# The POSIX port: map files, outputs, baselines and the `safepath` CLI.
add_library(safepath_posix STATIC
  maps/grid_map.cpp
  maps/map_generators.cpp
  output/png.cpp
  output/svg_scene.cpp
  baselines/astar.cpp
  cli/arguments.cpp
  cli/plan_options.cpp
  cli/plan_command.cpp
  cli/bench_command.cpp
)
target_include_directories(safepath_posix PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(safepath_posix PUBLIC safepath_core)
target_compile_options(safepath_posix PRIVATE ${SAFEPATH_WARNINGS})

add_executable(safepath cli/main.cpp)
target_link_libraries(safepath PRIVATE safepath_posix)
target_compile_options(safepath PRIVATE ${SAFEPATH_WARNINGS})
