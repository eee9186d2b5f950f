
add_executable(safepath_tests
  core/app/test_firmware_loop.cpp
  core/app/test_mission.cpp
  core/math/test_elementary.cpp
  core/plan/test_ext_float.cpp
  core/plan/test_distance_transform.cpp
  core/plan/test_cdt.cpp
  core/plan/test_hnn_params.cpp
  core/plan/test_hnn_field.cpp
  core/plan/test_hnn_field_paged.cpp
  core/plan/test_planner_properties.cpp
  core/plan/test_movingai.cpp
  core/plan/test_online.cpp
  core/plan/test_unknown_cost.cpp
  core/plan/test_keepout.cpp
  core/plan/test_step_path.cpp
  port_posix/test_grid_map.cpp
  port_posix/test_exploration.cpp
  port_posix/test_baselines.cpp
  hal/test_p2os_packet.cpp
  hal/test_p2os_client.cpp
  port_posix/test_robot_sim.cpp
  port_posix/test_aria_motion_replay.cpp
  port_posix/test_closed_loop.cpp
  port_posix/test_campaign.cpp
  core/nav/test_grid_pose.cpp
  core/nav/test_occupancy_grid.cpp
  core/nav/test_follower.cpp
  core/nav/test_sonar_health.cpp
  core/nav/test_navigator_dead_disc.cpp
  core/nav/test_navigator_speed.cpp
  core/nav/test_look_ahead.cpp
  core/nav/test_proximity_guard.cpp
  core/nav/test_unseen_space.cpp
)
target_compile_definitions(safepath_tests PRIVATE SAFEPATH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                  SAFEPATH_WORLDS_DIR="${PROJECT_SOURCE_DIR}/port_posix/worlds")
target_link_libraries(safepath_tests PRIVATE safepath_posix Catch2::Catch2WithMain)
target_compile_options(safepath_tests PRIVATE ${SAFEPATH_WARNINGS})
# --warn NoTests: a test name CTest mangles (a ";" splits it) must fail, not
# pass by running nothing.
catch_discover_tests(safepath_tests TEST_SPEC "~[realtime]" EXTRA_ARGS --warn NoTests)
# The real-time loop measures its own period: alone, so a parallel test
# does not take its core (34 ms of jitter were seen under ctest -j2).
add_test(NAME realtime_loop COMMAND safepath_tests "[realtime]" --warn NoTests)
set_tests_properties(realtime_loop PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)

# Global operator new / malloc are replaced here, so this test has its own binary.
add_executable(safepath_allocation_tests core/test_allocation.cpp)
target_link_libraries(safepath_allocation_tests PRIVATE safepath_posix Catch2::Catch2WithMain)
target_compile_options(safepath_allocation_tests PRIVATE ${SAFEPATH_WARNINGS})
catch_discover_tests(safepath_allocation_tests EXTRA_ARGS --warn NoTests)

# The CLI as a user runs it: exit codes, one-line errors, outputs.
set(CLI_CASE ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_case.sh)
set(OFFICE ${PROJECT_SOURCE_DIR}/port_posix/worlds/office.map)
set(CLI_DATA ${CMAKE_CURRENT_SOURCE_DIR}/cli/data)
function(safepath_cli_case name expected stream needle)
  add_test(NAME cli.${name} COMMAND sh ${CLI_CASE} ${expected} ${stream} "${needle}" -- $<TARGET_FILE:safepath> ${ARGN})
endfunction()
safepath_cli_case(help 0 stdout "usage: safepath plan" plan --help)
safepath_cli_case(top_help 0 stdout "commands:" --help)
safepath_cli_case(plan_ok 0 stdout "\"status\":\"ok\"" plan --map ${OFFICE} --start 5,5 --goal 94,94 --json)
safepath_cli_case(plan_converge 0 stdout "\"converged\":true" plan --map ${OFFICE} --start 5,5 --goal 94,94 --converge --json)
safepath_cli_case(start_blocked 1 stdout "\"status\":\"start_blocked\"" plan --map ${OFFICE} --start 0,0 --goal 94,94 --json)
safepath_cli_case(goal_blocked 1 stdout "\"status\":\"goal_blocked\"" plan --map ${OFFICE} --start 5,5 --goal 99,99 --json)
safepath_cli_case(no_path 1 stdout "\"status\":\"no_path\"" plan --map ${CLI_DATA}/split.map --start 1,1 --goal 8,1 --json)
safepath_cli_case(out_of_bounds 2 stderr "goal 100,5 lies outside the 100x100 map (cells 0..99, 0..99)" plan --map ${OFFICE} --start 5,5 --goal 100,5 --json)
safepath_cli_case(run_out_of_bounds 2 stderr "start 200,5 lies outside the 100x100 map" run --port tcp:127.0.0.1:9 --start 200,5 --goal 5,5)
safepath_cli_case(run_no_robot 3 log "no P2OS robot answered on tcp:127.0.0.1:9 within 1 s" run --port tcp:127.0.0.1:9 --goal 20,8 --connect-timeout 1 --csv /dev/null)
safepath_cli_case(run_bad_robot 2 stderr "--robot needs p2dx, p2de or p2at" run --port tcp:127.0.0.1:9 --goal 20,8 --robot box)
safepath_cli_case(demo_bad_faults 2 stderr "cut-rx needs START+DURATION" demo --link-faults cut-rx=5)
safepath_cli_case(paper_params 2 stderr "strictly greater than 2*m*d" plan --map ${OFFICE} --start 5,5 --goal 94,94 --A 8 --m 1)
safepath_cli_case(bad_number 2 stderr "--ks needs a number" plan --map ${OFFICE} --start 5,5 --goal 94,94 --ks abc)
safepath_cli_case(missing_map 2 stderr "cannot open map file" plan --map /nonexistent.map --start 1,1 --goal 2,2)
safepath_cli_case(missing_goal 2 stderr "--goal is required" plan --map ${OFFICE} --start 1,1)
safepath_cli_case(unknown_option 2 stderr "unknown option '--frobnicate'" plan --frobnicate)
safepath_cli_case(bad_cell 2 stderr "--start needs X,Y" plan --map ${OFFICE} --start 1 --goal 2,2)
safepath_cli_case(malformed_map 2 stderr "row 1 has 3 cells, expected 4" plan --map ${CLI_DATA}/short_row.map --start 0,0 --goal 1,0)
safepath_cli_case(oversized_map 2 stderr "largest compiled planner capacity is 1024x1024" plan --map ${CLI_DATA}/oversized.map --start 0,0 --goal 1,0)
safepath_cli_case(pgm_map 0 stdout "\"status\":\"ok\"" plan --map ${CLI_DATA}/room.pgm --start 1,1 --goal 6,4 --json)
safepath_cli_case(unknown_command 2 stderr "unknown command 'fly'" fly)
safepath_cli_case(bench_help 0 stdout "usage: safepath bench" bench --help)
set(LAK304D ${CMAKE_CURRENT_SOURCE_DIR}/data/movingai/lak304d.map)
safepath_cli_case(bench_baselines 0 stdout "\"navfn_full_ms\":" bench --map ${LAK304D} --start 55,12 --goal 116,182 --repeat 2 --json)
safepath_cli_case(bench_ratio_of_minima 0 stdout "\"ratio_of_minima_vs_navfn_full\":" bench --map ${LAK304D} --start 55,12 --goal 116,182 --repeat 2 --json)
safepath_cli_case(bench_processes 0 stdout "\"max_over_min\":" bench --map ${LAK304D} --start 55,12 --goal 116,182 --repeat 1 --processes 2 --json)
safepath_cli_case(bench_bad_processes 2 stderr "--processes needs 1..100" bench --processes 0)
safepath_cli_case(explore_ok 0 stdout "\"status\":\"reached\"" explore --map ${OFFICE} --start 5,5 --goal 94,94 --json)
safepath_cli_case(explore_round_trip 0 stdout "leg 3: (5,5) -> (94,94) reached" explore --map ${OFFICE} --start 5,5 --goal 94,94 --round-trip 3)
safepath_cli_case(explore_unreachable 1 stdout "\"status\":\"unreachable\"" explore --map ${CLI_DATA}/split.map --start 1,1 --goal 8,1 --json)
safepath_cli_case(explore_step_limit 1 stdout "\"status\":\"step_limit\"" explore --map ${OFFICE} --start 5,5 --goal 94,94 --max-decisions 20 --json)
safepath_cli_case(explore_goal_blocked 1 stdout "\"status\":\"goal_blocked\"" explore --map ${OFFICE} --start 5,5 --goal 0,0 --json)
safepath_cli_case(explore_bad_sense 2 stderr "--sense needs 'los' or 'disc'" explore --map ${OFFICE} --start 5,5 --goal 94,94 --sense radar)
safepath_cli_case(explore_paper_params 2 stderr "strictly greater than 2*m*d" explore --map ${OFFICE} --start 5,5 --goal 94,94 --A 8)
safepath_cli_case(explore_help 0 stdout "usage: safepath explore" explore --help)
safepath_cli_case(explore_bounded 0 stdout "\"status\":\"reached\"" explore --map ${OFFICE} --start 5,5 --goal 94,94 --sweep-bound 4 --json)
safepath_cli_case(explore_bad_bound 2 stderr "--sweep-bound needs an integer" explore --map ${OFFICE} --start 5,5 --goal 94,94 --sweep-bound -1)
add_test(NAME cli.explore_outputs COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_explore_outputs.sh $<TARGET_FILE:safepath> ${OFFICE})
safepath_cli_case(demo_default 0 stdout "collisions: 0" demo --svg ${CMAKE_CURRENT_BINARY_DIR}/demo.svg --csv ${CMAKE_CURRENT_BINARY_DIR}/demo.csv)
safepath_cli_case(demo_json 0 stdout "\"legs\":[{\"reached\":true" demo --json --svg ${CMAKE_CURRENT_BINARY_DIR}/demo2.svg --csv ${CMAKE_CURRENT_BINARY_DIR}/demo2.csv)
safepath_cli_case(eval_help 0 stdout "usage: safepath eval" eval --help)
safepath_cli_case(eval_bad_seeds 2 stderr "--seeds needs 1 to 1000" eval --seeds 0)
safepath_cli_case(eval_bad_guard 2 stderr "--guard-mm needs 0 to 500" eval --guard-mm -1)
safepath_cli_case(demo_bad_margin 2 stderr "--margin-mm needs 0 to 500" demo --margin-mm 501)
safepath_cli_case(eval_bad_margin_strength 2 stderr "--margin-strength needs 0 to 100" eval --margin-strength 101)
safepath_cli_case(demo_bad_trail_credit 2 stderr "--trail-credit-m needs 0 to 10 (m)" demo --trail-credit-m 11)
safepath_cli_case(demo_bad_unseen_speed 2 stderr "--unseen-speed needs 0 to 1000 (mm/s)" demo --unseen-speed -5)
safepath_cli_case(eval_unseen_speed_off_one_run 0 stdout "\"summary\":{\"runs\":1,\"round_trips\":1,\"runs_with_contact\":0" eval --pairs 1 --seeds 1 --jobs 1 --unseen-speed 0 --json)
safepath_cli_case(eval_bad_himm_threshold 2 stderr "--himm-threshold needs 1 to 15" eval --himm-threshold 0)
safepath_cli_case(eval_bad_network 2 stderr "A must be strictly greater than 2*m*d" eval --A 8)
safepath_cli_case(eval_refuses_robot_radius 2 stderr "unknown option '--robot-radius'" eval --robot-radius 3)
safepath_cli_case(eval_ku_zero_one_run 0 stdout "\"summary\":{\"runs\":1,\"round_trips\":1,\"runs_with_contact\":0" eval --pairs 1 --seeds 1 --jobs 1 --ku 0 --json)
safepath_cli_case(demo_missing_value 2 stderr "--svg needs a value before '--csv'" demo --svg --csv out.csv)
safepath_cli_case(eval_one_run 0 stdout "\"summary\":{\"runs\":1,\"round_trips\":1,\"runs_with_contact\":0" eval --pairs 1 --seeds 1 --jobs 1 --json)
# The campaign at a reduced size: the suite's first 4 pairs (office, furnished rooms,
# corridor, warehouse) under seeds 1 and 2: every round trip, no contact (exit 0).
safepath_cli_case(eval_reduced_campaign 0 stdout "\"summary\":{\"runs\":8,\"round_trips\":8,\"runs_with_contact\":0" eval --pairs 4 --seeds 2 --json)
safepath_cli_case(eval_save_worlds_bad_dir 2 stderr "cannot write '/nonexistent-safepath-dir/office.map'" eval --save-worlds /nonexistent-safepath-dir --pairs 1 --seeds 1)
safepath_cli_case(demo_bad_start 2 stderr "start and goal must be free cells" demo --start 0,0)
safepath_cli_case(sim_help 0 stdout "usage: safepath sim" sim --help)
safepath_cli_case(run_help 0 stdout "usage: safepath run" run --help)
safepath_cli_case(run_bad_port 2 stderr "cannot open /nonexistent/tty" run --port /nonexistent/tty --goal 5,5)
safepath_cli_case(run_no_goal 2 stderr "--goal is required" run --port /dev/null)
add_test(NAME cli.sim_run_tcp COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_sim_run.sh $<TARGET_FILE:safepath>)
add_test(NAME cli.link_faults_tcp COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_link_cli.sh $<TARGET_FILE:safepath>)
set_tests_properties(cli.link_faults_tcp PROPERTIES TIMEOUT 240)
set_tests_properties(cli.sim_run_tcp PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
add_test(NAME cli.outputs COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_outputs.sh $<TARGET_FILE:safepath> ${OFFICE})

# Golden data of the on-target tests (tests/target/), recorded on the host.
add_executable(safepath_record_target_data target/record_target_data.cpp)
target_link_libraries(safepath_record_target_data PRIVATE safepath_posix)
target_compile_options(safepath_record_target_data PRIVATE ${SAFEPATH_WARNINGS})
target_compile_definitions(safepath_record_target_data PRIVATE SAFEPATH_WORLDS_DIR="${PROJECT_SOURCE_DIR}/port_posix/worlds")
add_custom_target(record-target-data
  COMMAND safepath_record_target_data ${CMAKE_CURRENT_SOURCE_DIR}/target/data
  COMMENT "Re-recording tests/target/data from the host build")
add_test(NAME target_data_current
  COMMAND ${CMAKE_COMMAND} -DRECORDER=$<TARGET_FILE:safepath_record_target_data> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/target_data
          -DCOMMITTED=${CMAKE_CURRENT_SOURCE_DIR}/target/data -P ${CMAKE_CURRENT_SOURCE_DIR}/target/check_target_data.cmake)

# Formatting (.clang-format), required where the test command installs clang-format.
find_program(SAFEPATH_CLANG_FORMAT NAMES clang-format clang-format-14)
add_test(NAME source_format
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${SAFEPATH_CLANG_FORMAT}
                 -DREQUIRE=${SAFEPATH_REQUIRE_TESTS} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(source_format PROPERTIES SKIP_RETURN_CODE 77)

# The freestanding rule, checked on the host before a target build meets it.
add_test(NAME core_includes_freestanding
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCXX=${CMAKE_CXX_COMPILER} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/core/check_freestanding_includes.cmake)
