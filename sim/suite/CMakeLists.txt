# Suites: the suite file, its variations, shards and manifests, the process pool that runs
# `clearance run` children, Slurm submission, and the suite report.
add_library(clearance_suite STATIC
  suite_file.cpp
  variations.cpp
  shards.cpp
  process_pool.cpp
  suite_runner.cpp
  slurm.cpp
  suite_statistics.cpp
  passes_table.cpp
  paired_passes.cpp
  median_gain.cpp
  suite_report.cpp
  robustness_table.cpp
  report_markdown.cpp
  report_html.cpp
  report_files.cpp
)
target_include_directories(clearance_suite PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clearance_suite PUBLIC clearance_figures clearance_results clearance_loop clearance_common)
target_include_directories(clearance_suite SYSTEM PRIVATE ${FCCP_INCLUDE_DIR})
