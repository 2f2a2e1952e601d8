# Learner comparisons (laylearn compare): learning runs of several learners and seeds, their
# recommendations measured on shared fresh trials, the statistics, tables and plots.
add_library(laylearn_compare
  comparison.cpp
  comparison_measure.cpp
  comparison_plan.cpp
  comparison_plot.cpp
  comparison_report.cpp
  comparison_stats.cpp)
target_link_libraries(laylearn_compare
  PUBLIC laylearn_core laylearn_learn laylearn_eval laylearn_tasks laylearn_runs laylearn_report
  PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
