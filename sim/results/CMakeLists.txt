# What a run measured and the files it leaves: metrics, summary.json, timing.json, CSVs.
add_library(clearance_results STATIC
  metrics.cpp
  collision_events.cpp
  comfort.cpp
  road_compliance.cpp
  time_to_collision.cpp
  progress.cpp
  checks.cpp
  thresholds.cpp
  oscillation.cpp
  run_summary.cpp
  run_timing.cpp
  trajectories.cpp
  run_profile.cpp
  run_outputs.cpp
)
target_include_directories(clearance_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clearance_results PUBLIC clearance_loop clearance_common)
