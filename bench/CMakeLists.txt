# Benchmarks: measured here, reported in the README, never asserted in tests.
add_library(clearance_bench_problems STATIC bench_problems.cpp)
target_include_directories(clearance_bench_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clearance_bench_problems PUBLIC clearance_controller)

add_executable(solver_bench solver_bench.cpp)
target_link_libraries(solver_bench PRIVATE clearance_bench_problems CLI11::CLI11 fmt::fmt)

# Closed loop with SUMO: wall time per simulated second by part of the loop.
add_executable(closed_loop_bench closed_loop_bench.cpp)
target_link_libraries(closed_loop_bench PRIVATE clearance_sim CLI11::CLI11 fmt::fmt)
target_compile_definitions(closed_loop_bench PRIVATE CLEARANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
