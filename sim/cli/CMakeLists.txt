# The `clearance` program: main and one file per subcommand (argument parsing and printing).
# Without SUMO (CLEARANCE_BUILD_SIM=OFF) it has `solve`, `bench`, `report` and `compare`.
set(_commands main.cpp solve_command.cpp bench_command.cpp report_command.cpp compare_command.cpp)
if(CLEARANCE_BUILD_SIM)
  list(APPEND _commands run_command.cpp suite_command.cpp replay_command.cpp identify_command.cpp)
endif()
add_executable(clearance ${_commands})
target_link_libraries(clearance PRIVATE clearance_compare clearance_suite clearance_bench clearance_controller CLI11::CLI11 fmt::fmt)
if(CLEARANCE_BUILD_SIM)
  target_link_libraries(clearance PRIVATE clearance_world)
  target_compile_definitions(clearance PRIVATE CLEARANCE_WITH_SUMO=1)
endif()
set_target_properties(clearance PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
