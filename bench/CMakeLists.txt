# Benchmarks: measured here, reported in the README, never asserted in tests.
# clearance_bench: the seeded cold-start problem set and the closed-loop problem sequences
# (built-in and recorded) that `clearance bench` replays.
add_library(clearance_bench STATIC bench_problems.cpp problem_sequences.cpp)
target_include_directories(clearance_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clearance_bench PUBLIC clearance_controller clearance_common)

add_executable(solver_bench solver_bench.cpp)
target_link_libraries(solver_bench PRIVATE clearance_bench CLI11::CLI11 fmt::fmt)

# Closed loop with SUMO: wall time per simulated second by part of the loop.
if(CLEARANCE_BUILD_SIM)
  add_executable(closed_loop_bench closed_loop_bench.cpp)
  target_link_libraries(closed_loop_bench PRIVATE clearance_world clearance_results clearance_suite CLI11::CLI11 fmt::fmt)
  target_compile_definitions(closed_loop_bench PRIVATE CLEARANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
