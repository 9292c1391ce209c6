# The `clearance` program: one subcommand per file.
add_executable(clearance
  main.cpp
  solve_command.cpp
)
target_link_libraries(clearance PRIVATE clearance_controller CLI11::CLI11 fmt::fmt)
set_target_properties(clearance PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
