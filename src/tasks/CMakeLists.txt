add_library(laylearn_tasks
  acquisition_behaviour.cpp
  acquisition_policy.cpp
  acquisition_summary.cpp
  acquisition_worker.cpp
  ball_acquisition.cpp
  ball_under_robot.cpp
  benchmark_tasks.cpp
  gait_traversal.cpp
  reopened_task.cpp
  shifted_quadratic.cpp
  task_registry.cpp
  trace_store.cpp
  traversal_summary.cpp
  traversal_trace.cpp)
target_link_libraries(laylearn_tasks PUBLIC laylearn_core laylearn_robot PRIVATE laylearn_field $<BUILD_INTERFACE:laylearn_warnings>)
