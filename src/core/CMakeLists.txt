add_library(laylearn_core
  atomic_file.cpp
  base64.cpp
  config_node.cpp
  duration.cpp
  errors.cpp
  excerpt.cpp
  format.cpp
  jsonl_log.cpp
  parameter_space.cpp
  policy_file.cpp
  prefixed_lines.cpp
  stop_request.cpp
  rng.cpp
  seed.cpp
  sha256.cpp
  stats.cpp
  task.cpp)
target_include_directories(laylearn_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(laylearn_core
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE Boost::headers laylearn_warnings)
