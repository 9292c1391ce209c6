include(Catch)

# One Catch2 executable per layer, its sources the layer's test files (one per concept).
# Labels: unit (no SUMO linked: checked by the `unit_tests_link_no_sumo` test), alloc (the
# malloc-interposing SQP test, not run under the sanitizers), golden, sumo, closed_loop, suite, slurm,
# cli (the `clearance compare` contracts on the committed CI baseline; no SUMO needed),
# gui (sumo-gui under Xvfb), browser (headless Chromium).
function(clearance_test_executable name label)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${name} test_main.cpp ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Catch2::Catch2 fmt::fmt)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE CLEARANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CLEARANCE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  catch_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT ${T_TIMEOUT} ENVIRONMENT SUMO_HOME=/usr/share/sumo)
endfunction()

clearance_test_executable(common_tests unit LIBS clearance_common SOURCES
  common/test_validation.cpp
  common/test_json_reader.cpp
  common/test_yaml_reader.cpp
  common/test_files.cpp
  common/test_text_format.cpp
  common/test_deterministic_rng.cpp
  common/test_subprocess.cpp
  common/test_output_dir.cpp
  common/test_interrupt.cpp)

clearance_test_executable(controller_tests unit LIBS clearance_controller SOURCES
  controller/test_vehicle_model.cpp
  controller/test_tracking_error.cpp
  controller/test_safety_function.cpp
  controller/test_stage_cost.cpp
  controller/test_comfort_rows.cpp
  controller/test_object_geometry.cpp
  controller/test_solve_time_stats.cpp
  controller/test_condensed_problem.cpp
  controller/test_mpc_solvers.cpp
  controller/test_object_selector.cpp
  controller/test_tube_builder.cpp
  controller/test_problem_json.cpp
  controller/test_receding_horizon_controller.cpp
  controller/test_sqp_solver.cpp
  controller/test_ipopt_solver.cpp
  controller/test_solver.cpp)

# Heap allocations of the SQP backend per solve (malloc interposed: its own executable).
add_executable(sqp_allocation_tests controller/test_sqp_allocations.cpp)
target_link_libraries(sqp_allocation_tests PRIVATE clearance_controller Catch2::Catch2)
target_include_directories(sqp_allocation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sqp_allocation_tests PRIVATE CLEARANCE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(sqp_allocation_tests PROPERTIES LABELS alloc)

clearance_test_executable(planner_tests unit LIBS clearance_planner SOURCES
  planner/test_route_path.cpp
  planner/test_prediction.cpp
  planner/test_planner.cpp
  planner/test_overtake.cpp
  planner/test_random_route.cpp
  planner/test_safety_speed.cpp
  planner/test_lateral_reach.cpp)

clearance_test_executable(plant_tests unit LIBS clearance_plant SOURCES
  plant/test_kinematic_plant.cpp
  plant/test_longitudinal_dynamics.cpp
  plant/test_dynamic_bicycle.cpp
  plant/test_delay_compensation.cpp)

clearance_test_executable(sensing_tests unit LIBS clearance_sensing SOURCES
  sensing/test_sensing.cpp)

clearance_test_executable(loop_tests unit LIBS clearance_loop clearance_results SOURCES
  loop/test_scenario.cpp
  loop/test_closed_loop_scripted.cpp)

clearance_test_executable(results_tests unit LIBS clearance_results SOURCES
  results/test_metrics.cpp
  results/test_collision_events.cpp
  results/test_oscillation.cpp
  results/test_comfort.cpp
  results/test_road_compliance.cpp
  results/test_time_to_collision.cpp
  results/test_progress.cpp
  results/test_checks.cpp
  results/test_run_summary.cpp
  results/test_run_outputs.cpp
  results/test_trajectories.cpp
  results/test_run_profile.cpp)

clearance_test_executable(figures_tests unit LIBS clearance_figures SOURCES
  figures/test_run_figure.cpp
  figures/test_histogram_figure.cpp
  figures/test_label_placement.cpp
  figures/test_profile_figure.cpp
  figures/test_replay_page.cpp
  figures/test_speed_clearance_figure.cpp)

clearance_test_executable(suite_tests unit LIBS clearance_suite SOURCES
  suite/test_suite_file.cpp
  suite/test_variations.cpp
  suite/test_shards.cpp
  suite/test_suite_runner.cpp
  suite/test_suite_report.cpp
  suite/test_perturbations.cpp
  suite/test_passes_table.cpp
  suite/test_median_gain.cpp
  suite/test_report_html.cpp)

clearance_test_executable(compare_tests unit LIBS clearance_compare SOURCES
  compare/test_comparison.cpp)

# The unit-test executables link no SUMO (ldd on each).
add_test(NAME unit_tests_link_no_sumo COMMAND ${CMAKE_COMMAND}
  "-DEXECUTABLES=$<JOIN:$<TARGET_FILE:common_tests>;$<TARGET_FILE:controller_tests>;$<TARGET_FILE:sqp_allocation_tests>;$<TARGET_FILE:planner_tests>;$<TARGET_FILE:plant_tests>;$<TARGET_FILE:sensing_tests>;$<TARGET_FILE:loop_tests>;$<TARGET_FILE:results_tests>;$<TARGET_FILE:figures_tests>;$<TARGET_FILE:suite_tests>;$<TARGET_FILE:compare_tests>,|>"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/no_sumo_link_test.cmake)
set_tests_properties(unit_tests_link_no_sumo PROPERTIES LABELS unit)

# The command-line contracts of `clearance solve` and `clearance bench`, against the real binary.
add_test(NAME cli_solve COMMAND ${CMAKE_COMMAND}
  -DCLEARANCE=$<TARGET_FILE:clearance> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_solve
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_solve_test.cmake)
# `clearance solve` under careless input: parser limits, absurd magnitudes, honest statuses (issue 14).
add_test(NAME cli_solve_robustness COMMAND ${CMAKE_COMMAND}
  -DCLEARANCE=$<TARGET_FILE:clearance> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_solve_robustness
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_solve_robustness_test.cmake)
set_tests_properties(cli_solve_robustness PROPERTIES TIMEOUT 300)
add_test(NAME cli_bench COMMAND ${CMAKE_COMMAND}
  -DCLEARANCE=$<TARGET_FILE:clearance> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bench
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_bench_test.cmake)

# `clearance compare` against the committed CI baseline (results/baselines/ci): itself (exit 0),
# every biasing clearance 0.3 m lower (exit 1), a collision added (exit 1), bad input (exit 2).
foreach(_mode self lowered_clearance added_collision bad_input)
  string(REPLACE "lowered_clearance" "lowered" _arg ${_mode})
  string(REPLACE "added_collision" "collision" _arg ${_arg})
  add_test(NAME compare_${_mode} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_compare_test.sh $<TARGET_FILE:clearance>
    ${PROJECT_SOURCE_DIR}/results/baselines/ci ${CMAKE_CURRENT_BINARY_DIR}/compare_${_mode} ${_arg})
  set_tests_properties(compare_${_mode} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# Golden problems (tests/data/golden, generated by the independent scipy oracle
# tests/oracle/make_instances.py): every instance solved by every backend listed in
# CLEARANCE_SOLVERS_UNDER_TEST, the solution checked by tests/oracle/check_solution.py
# (cost reproduced, violation <= 1e-4, cost within 0.1% of the reference optimum).
# Needs numpy + scipy for CLEARANCE_ORACLE_PYTHON; without them the tests FAIL (not skip).
if(NOT DEFINED CLEARANCE_SOLVERS_UNDER_TEST)
  set(CLEARANCE_SOLVERS_UNDER_TEST sqp ipopt nlopt)
endif()
set(CLEARANCE_ORACLE_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy and scipy, for tests/oracle")
execute_process(COMMAND ${CLEARANCE_ORACLE_PYTHON} -c "import numpy, scipy" RESULT_VARIABLE _oracle_py_rc
  OUTPUT_QUIET ERROR_QUIET)
if(NOT _oracle_py_rc EQUAL 0)
  message(WARNING "${CLEARANCE_ORACLE_PYTHON} lacks numpy/scipy: the golden tests will fail "
    "(apt-get install python3-scipy, or set CLEARANCE_ORACLE_PYTHON)")
endif()
file(GLOB _golden_expected CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/golden/*.expected.json)
foreach(_expected IN LISTS _golden_expected)
  string(REGEX REPLACE "\\.expected\\.json$" ".json" _problem "${_expected}")
  get_filename_component(_name "${_problem}" NAME_WE)
  foreach(_solver IN LISTS CLEARANCE_SOLVERS_UNDER_TEST)
    add_test(NAME golden.${_solver}.${_name} COMMAND ${CMAKE_COMMAND}
      -DCLEARANCE=$<TARGET_FILE:clearance> -DSOLVER=${_solver} -DPROBLEM=${_problem} -DEXPECTED=${_expected}
      -DPYTHON=${CLEARANCE_ORACLE_PYTHON} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/oracle/check_solution.py
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/golden/${_solver}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/oracle/golden_test.cmake)
    set_tests_properties(golden.${_solver}.${_name} PROPERTIES LABELS golden TIMEOUT 120)
  endforeach()
endforeach()
add_test(NAME golden.oracle_selftest COMMAND ${CLEARANCE_ORACLE_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/oracle/test_reference_ocp.py)
set_tests_properties(golden.oracle_selftest PROPERTIES LABELS golden TIMEOUT 300)

if(NOT CLEARANCE_BUILD_SIM)
  return()
endif()

# The SUMO world adapter against real SUMO: perception, ego placement, the planner on SUMO's
# road models, the maps.
clearance_test_executable(world_tests sumo LIBS clearance_world clearance_results SOURCES
  world/test_sumo_world.cpp
  world/test_planner_on_sumo.cpp)
add_test(NAME maps_current COMMAND ${CMAKE_COMMAND} -DMAPS=${PROJECT_SOURCE_DIR}/maps
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/maps_current -P ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop/maps_current.cmake)
set_tests_properties(maps_current PROPERTIES LABELS sumo)
# Junction geometry of the city nets (maps/build_maps.sh): no car turn of the Braunschweig nets
# loops back, and the two junctions where the unmirrored left-hand rebuilds caused collisions keep
# crossing paths clear of the stop lines.
add_test(NAME maps_geometry COMMAND ${CLEARANCE_ORACLE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop/maps_geometry.py
  --turns-forward ${PROJECT_SOURCE_DIR}/maps/braunschweig.net.xml ${PROJECT_SOURCE_DIR}/maps/braunschweig_lefthand.net.xml
  --stop-lines-clear ${PROJECT_SOURCE_DIR}/maps/braunschweig_lefthand.net.xml cluster_104171179_28142770_28298581_28298587
  --stop-lines-clear ${PROJECT_SOURCE_DIR}/maps/acosta_lefthand.net.xml 27
  --opposing-apart ${PROJECT_SOURCE_DIR}/maps/acosta.net.xml ${PROJECT_SOURCE_DIR}/maps/acosta_lefthand.net.xml
    ${PROJECT_SOURCE_DIR}/maps/braunschweig.net.xml ${PROJECT_SOURCE_DIR}/maps/braunschweig_lefthand.net.xml)
set_tests_properties(maps_geometry PROPERTIES LABELS sumo)

# Closed-loop regression: every scenario end to end with biasing off and on (tens of seconds).
clearance_test_executable(closed_loop_tests closed_loop TIMEOUT 600 LIBS clearance_world clearance_results SOURCES
  closed_loop/test_closed_loop.cpp
  closed_loop/test_plant_robustness.cpp
  closed_loop/test_lane_change.cpp
  closed_loop/test_overtake.cpp
  closed_loop/test_sumo_traffic.cpp
  closed_loop/test_pedestrian_in_path.cpp)
add_test(NAME cli_run COMMAND ${CMAKE_COMMAND}
  -DCLEARANCE=$<TARGET_FILE:clearance> -DSCENARIOS=${PROJECT_SOURCE_DIR}/scenarios
  -DMAPS=${PROJECT_SOURCE_DIR}/maps -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_run
  -P ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop/cli_run_test.cmake)
set_tests_properties(cli_run PROPERTIES LABELS closed_loop TIMEOUT 300)
# `clearance run` under careless input: YAML limits, scenario ranges, SUMO's refusals (issue 14).
add_test(NAME cli_run_input COMMAND ${CMAKE_COMMAND}
  -DCLEARANCE=$<TARGET_FILE:clearance> -DMAPS=${PROJECT_SOURCE_DIR}/maps -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_run_input
  -P ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop/cli_run_input_test.cmake)
set_tests_properties(cli_run_input PROPERTIES LABELS closed_loop TIMEOUT 300)
# `clearance identify`: a car's steering response and the settings that match the controller to it.
add_test(NAME cli_identify COMMAND ${CMAKE_COMMAND}
  -DCLEARANCE=$<TARGET_FILE:clearance> -DMAPS=${PROJECT_SOURCE_DIR}/maps -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_identify
  -P ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop/cli_identify_test.cmake)
set_tests_properties(cli_identify PROPERTIES LABELS cli TIMEOUT 120)
add_test(NAME cli_output_dirs COMMAND ${CMAKE_COMMAND}
  -DCLEARANCE=$<TARGET_FILE:clearance> -DSCENARIOS=${PROJECT_SOURCE_DIR}/scenarios
  -DMAPS=${PROJECT_SOURCE_DIR}/maps -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_output_dirs
  -P ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop/cli_output_dirs_test.cmake)
set_tests_properties(cli_output_dirs PROPERTIES LABELS closed_loop TIMEOUT 300)

# `clearance run --gui` and `clearance replay [--gui]` with sumo-gui under Xvfb: screenshots show
# the ego and both pedestrians, outputs byte-identical with and without the GUI (seconds).
add_test(NAME gui_run_replay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop/gui_test.sh
  $<TARGET_FILE:clearance> ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/maps
  ${CMAKE_CURRENT_BINARY_DIR}/gui_run_replay ${CLEARANCE_ORACLE_PYTHON})
set_tests_properties(gui_run_replay PROPERTIES LABELS "closed_loop;gui" TIMEOUT 300)

# Scenario suites end to end with the real binary and SUMO (tests/suite/): local, sharded into
# two directories and merged, bad input; and on a one-machine Slurm cluster the test starts
# itself (needs root, slurm-wlm and munge; skipped, exit 77, without them).
add_test(NAME suite_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/suite/suite_cli_test.sh
  $<TARGET_FILE:clearance> ${PROJECT_SOURCE_DIR}/scenarios/ci_suite.yaml ${CMAKE_CURRENT_BINARY_DIR}/suite_cli)
set_tests_properties(suite_cli PROPERTIES LABELS "suite" TIMEOUT 600 FIXTURES_SETUP ci_suite)

# report.html of that suite and a replay.html in headless Chromium: no console error, the
# histograms shown, sorting and the scrub bar working.
add_test(NAME report_html_chromium COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/suite/report_html_test.sh
  $<TARGET_FILE:clearance> ${CMAKE_CURRENT_BINARY_DIR}/suite_cli/all ${CMAKE_CURRENT_BINARY_DIR}/report_html_chromium
  ${CLEARANCE_ORACLE_PYTHON})
set_tests_properties(report_html_chromium PROPERTIES LABELS "suite;browser" TIMEOUT 300 FIXTURES_REQUIRED ci_suite)

# The CI gate: the CI suite run and compared with the committed baseline (results/baselines/ci).
add_test(NAME ci_baseline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/suite/ci_baseline_test.sh $<TARGET_FILE:clearance>
  ${PROJECT_SOURCE_DIR}/scenarios/ci_suite.yaml ${PROJECT_SOURCE_DIR}/results/baselines/ci
  ${CMAKE_CURRENT_BINARY_DIR}/ci_baseline)
set_tests_properties(ci_baseline PROPERTIES LABELS "suite" TIMEOUT 600)
add_test(NAME suite_interrupt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/suite/interrupt_test.py
  $<TARGET_FILE:clearance> ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/scenarios/ci_suite.yaml
  ${CMAKE_CURRENT_BINARY_DIR}/suite_interrupt)
set_tests_properties(suite_interrupt PROPERTIES LABELS "suite" TIMEOUT 300)
# Comfort limits across the whole urban suite (issue 11): no run above the lateral-acceleration
# limit by more than 0.1 m/s², biasing's median clearance gain >= 0.25 m (about a minute).
add_test(NAME urban_suite_comfort COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/suite/urban_comfort_test.sh
  $<TARGET_FILE:clearance> ${PROJECT_SOURCE_DIR}/scenarios/urban_suite.yaml ${CMAKE_CURRENT_BINARY_DIR}/urban_comfort)
set_tests_properties(urban_suite_comfort PROPERTIES LABELS "suite;closed_loop" TIMEOUT 900)
add_test(NAME suite_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/suite/slurm_suite_test.sh
  $<TARGET_FILE:clearance> ${PROJECT_SOURCE_DIR}/scenarios/ci_suite.yaml ${CMAKE_CURRENT_BINARY_DIR}/suite_slurm)
set_tests_properties(suite_slurm PROPERTIES LABELS "suite;slurm" TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
