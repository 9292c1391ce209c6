# The closed-loop harness library: world adapter, planner, closed loop, metrics, outputs, reports.
add_library(clearance_sim
  metrics.cpp
  run_outputs.cpp
  svg_figure.cpp
  histogram_figure.cpp
  report.cpp
  suite.cpp
  scenario.cpp
  route_path.cpp
  planner.cpp
  sumo_world.cpp
  closed_loop.cpp
)
target_include_directories(clearance_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clearance_sim PUBLIC clearance_controller fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp SUMO::libsumocpp)

# The `clearance` program: one subcommand per file.
add_executable(clearance
  main.cpp
  solve_command.cpp
  run_command.cpp
  suite_command.cpp
  report_command.cpp
  bench_command.cpp
)
target_link_libraries(clearance PRIVATE clearance_sim clearance_controller CLI11::CLI11 fmt::fmt)
set_target_properties(clearance PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
