add_library(laylearn_learn
  policy_gradient.cpp
  registry.cpp)
target_link_libraries(laylearn_learn PUBLIC laylearn_core PRIVATE laylearn_warnings)
