add_library(laylearn_core
  atomic_file.cpp
  base64.cpp
  config_node.cpp
  data_dir.cpp
  duration.cpp
  errors.cpp
  excerpt.cpp
  format.cpp
  jsonl_log.cpp
  output_directory.cpp
  parameter_space.cpp
  policy_file.cpp
  prefixed_lines.cpp
  stop_request.cpp
  rng.cpp
  run_log_records.cpp
  seed.cpp
  sha256.cpp
  stats.cpp
  task.cpp)
target_include_directories(laylearn_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/laylearn>)
target_link_libraries(laylearn_core
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE Boost::headers $<BUILD_INTERFACE:laylearn_warnings>)
# The build-tree fallback of the data folder (core/data_dir.hpp); an installed program finds its
# prefix's share/laylearn first.
set_source_files_properties(data_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS "LAYLEARN_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
