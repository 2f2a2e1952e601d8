add_library(laylearn_layered
  checkpoint.cpp
  comparison.cpp
  comparison_measure.cpp
  comparison_plan.cpp
  comparison_plot.cpp
  comparison_report.cpp
  comparison_stats.cpp
  jsonl_log.cpp
  learn_config.cpp
  learning_run.cpp
  run_directory.cpp)
target_link_libraries(laylearn_layered
  PUBLIC laylearn_core laylearn_learn laylearn_eval laylearn_tasks
  PRIVATE laylearn_warnings)
