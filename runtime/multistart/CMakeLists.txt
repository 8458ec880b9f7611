# `safeplan multistart`: worker processes, the resumable results CSV, progress and the
# repeatability summary (docs/MULTISTART.md).
add_library(safemotion_multistart
  run_record.cpp
  results_file.cpp
  worker_pool.cpp
  progress.cpp
  summary.cpp
  multistart.cpp
)
target_link_libraries(safemotion_multistart PUBLIC safemotion_planner)
