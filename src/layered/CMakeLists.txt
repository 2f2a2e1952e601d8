add_library(laylearn_layered
  checkpoint.cpp
  comparison.cpp
  comparison_measure.cpp
  comparison_plan.cpp
  comparison_plot.cpp
  comparison_report.cpp
  comparison_stats.cpp
  experiment.cpp
  layer.cpp
  learn_config.cpp
  learning_run.cpp
  manifest.cpp
  progress_estimate.cpp
  run_directory.cpp
  run_logs.cpp
  stack.cpp)
target_link_libraries(laylearn_layered
  PUBLIC laylearn_core laylearn_learn laylearn_eval laylearn_tasks
  PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
