add_library(laylearn_tasks
  acquisition_policy.cpp
  benchmark_tasks.cpp
  gait_traversal.cpp
  shifted_quadratic.cpp
  task_registry.cpp)
target_link_libraries(laylearn_tasks PUBLIC laylearn_core laylearn_robot PRIVATE laylearn_warnings)
