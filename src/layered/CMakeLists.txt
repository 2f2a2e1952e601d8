# Layered learning: experiment files, layers, the stack learned bottom-up with each result frozen
# and handed up, the manifest, stale layers and re-opened parameters.
add_library(laylearn_layered
  experiment.cpp
  layer.cpp
  manifest.cpp
  stack.cpp)
target_link_libraries(laylearn_layered
  PUBLIC laylearn_core laylearn_learn laylearn_eval laylearn_tasks laylearn_runs
  PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
