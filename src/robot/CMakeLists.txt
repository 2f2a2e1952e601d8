add_library(laylearn_robot
  joints.cpp
  kinematics.cpp
  model.cpp
  mujoco_fk.cpp
  robot.cpp
  servo.cpp)
target_include_directories(laylearn_robot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(laylearn_robot
  PUBLIC laylearn_core mujoco::mujoco
  PRIVATE laylearn_warnings)
target_compile_definitions(laylearn_robot PRIVATE LAYLEARN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
