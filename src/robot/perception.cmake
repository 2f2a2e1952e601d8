# The simulated senses and the field geometry (branch `world`): a library of its own so that it
# merges beside the robot body's targets without conflict.
add_library(laylearn_perception
  ${CMAKE_CURRENT_LIST_DIR}/field_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/head_tracker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/localisation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/perception.cpp
  ${CMAKE_CURRENT_LIST_DIR}/perception_config.cpp)
target_link_libraries(laylearn_perception
  PUBLIC laylearn_core mujoco::mujoco
  PRIVATE laylearn_warnings)
