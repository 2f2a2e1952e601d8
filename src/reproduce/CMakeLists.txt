# `laylearn reproduce`: learns (through layered/) and evaluates (eval/, tasks/), then reports
# (report/), so it is the room after both.
add_library(laylearn_reproduce
  evaluations.cpp
  paper_report.cpp
  plan.cpp
  reproduction.cpp)
target_link_libraries(laylearn_reproduce
  PUBLIC laylearn_core laylearn_runs laylearn_layered laylearn_compare laylearn_report laylearn_eval laylearn_tasks
  PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
