include(Catch)

# Controller tests: no SUMO linked.
add_executable(controller_tests
  test_main.cpp
  test_vehicle_model.cpp
  test_tracking_error.cpp
  test_safety_function.cpp
  test_condensed_problem.cpp
  test_mpc_solvers.cpp
  test_object_selector.cpp
  test_problem_json.cpp
  test_receding_horizon_controller.cpp
)
target_link_libraries(controller_tests PRIVATE clearance_controller Catch2::Catch2 fmt::fmt)
target_compile_definitions(controller_tests PRIVATE CLEARANCE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(controller_tests)

# The command-line contract of `clearance solve`, run against the real binary.
add_test(NAME cli_solve COMMAND ${CMAKE_COMMAND}
  -DCLEARANCE=$<TARGET_FILE:clearance> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_solve
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_solve_test.cmake)

# Harness tests (metrics, outputs, figures, reports): no SUMO needed.
add_executable(sim_tests
  test_main.cpp
  test_metrics.cpp
  test_run_outputs.cpp
)
target_link_libraries(sim_tests PRIVATE clearance_sim Catch2::Catch2 fmt::fmt)
catch_discover_tests(sim_tests)
