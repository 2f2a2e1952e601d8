# The live view (docs/report.md, "Live view"): watches learning runs through runs/'s
# LearningObserver and writes their page with report/; it runs the live trace's own trials
# (eval/, tasks/). Nothing below it links it.
add_library(laylearn_live
  live_trace.cpp
  live_view.cpp)
target_link_libraries(laylearn_live
  PUBLIC laylearn_core laylearn_runs laylearn_report laylearn_eval laylearn_tasks
  PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
