# Learning runs: the loop around any learner (budget, logs, checkpoints, resume), learn configs,
# the run directory and the observer interface the live view implements.
add_library(laylearn_runs
  checkpoint.cpp
  learn_config.cpp
  learning_run.cpp
  progress_estimate.cpp
  run_directory.cpp
  run_logs.cpp)
target_link_libraries(laylearn_runs
  PUBLIC laylearn_core laylearn_learn laylearn_eval laylearn_tasks
  PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
