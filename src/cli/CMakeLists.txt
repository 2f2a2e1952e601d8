configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.hpp @ONLY)
add_executable(laylearn
  main.cpp
  acquisition_command.cpp
  backend_options.cpp
  compare_command.cpp
  evaluate_command.cpp
  gait_command.cpp
  learn_command.cpp
  report_command.cpp
  reproduce_command.cpp
  robot_command.cpp
  robot_serve_command.cpp
  run_command.cpp
  shared_options.cpp
  stats_command.cpp
  trials_out.cpp
  version_command.cpp
  video_command.cpp)
target_include_directories(laylearn PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(laylearn PRIVATE laylearn_core laylearn_robot laylearn_tasks laylearn_eval laylearn_runs laylearn_layered laylearn_compare laylearn_report laylearn_live laylearn_reproduce CLI11::CLI11 $<BUILD_INTERFACE:laylearn_warnings>)
