# The POSIX port: map files, outputs, baselines and the `safepath` CLI.
# The office world is compiled in (worlds/bundled_world.h); the build
# re-configures when office.map changes (file(READ) alone would not).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/worlds/office.map)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/worlds/office.map SAFEPATH_OFFICE_MAP_TEXT)
configure_file(worlds/bundled_world.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/bundled_world.cpp @ONLY)
add_library(safepath_posix STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/bundled_world.cpp
  maps/grid_map.cpp
  maps/map_generators.cpp
  output/png.cpp
  output/svg_scene.cpp
  baselines/astar.cpp
  baselines/fast_astar.cpp
  baselines/grid_graph.cpp
  baselines/navfn_dijkstra.cpp
  baselines/dstar_lite.cpp
  explore/grid_sensor.cpp
  explore/exploration.cpp
  explore/explore_scene.cpp
  cli/explore_command.cpp
  cli/bench_explore.cpp
  p2sim/robot_sim.cpp
  p2sim/sim_pump.cpp
  serial/fd_serial.cpp
  serial/faulty_link.cpp
  serial/reopening_port.cpp
  firmware/experiment.cpp
  campaign/campaign.cpp
  cli/eval_command.cpp
  cli/demo_command.cpp
  cli/sim_command.cpp
  cli/run_command.cpp
  cli/arguments.cpp
  cli/plan_options.cpp
  cli/plan_command.cpp
  cli/bench_command.cpp
)
target_include_directories(safepath_posix PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(safepath_posix PUBLIC safepath_core util Threads::Threads)
target_compile_options(safepath_posix PRIVATE ${SAFEPATH_WARNINGS})

add_executable(safepath cli/main.cpp)
target_link_libraries(safepath PRIVATE safepath_posix)
target_compile_options(safepath PRIVATE ${SAFEPATH_WARNINGS})

# bench's suite: the MovingAI maps in the repository (--data-dir overrides).
set_property(SOURCE cli/bench_command.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             SAFEPATH_MOVINGAI_DIR="${PROJECT_SOURCE_DIR}/tests/data/movingai")
