add_library(laylearn_robot
  # the body: model, joints, kinematics, servos
  joints.cpp
  kinematics.cpp
  model.cpp
  contact_filter.cpp
  frame_recording.cpp
  mujoco_fk.cpp
  body_trace.cpp
  robot.cpp
  servo.cpp
  # the walk
  gait_params.cpp
  locus.cpp
  walk_engine.cpp
  gait_file.cpp
  pose_filter.cpp
  walk_measure.cpp
  # the senses and the field
  field_geometry.cpp
  ground_pose.cpp
  ball_estimate.cpp
  head_tracker.cpp
  localisation.cpp
  percept_delay.cpp
  perception.cpp
  perception_config.cpp
  # the motions of ball acquisition
  ball_search.cpp
  capture_motion.cpp
  kick_motion.cpp
  turn_motion.cpp)
target_include_directories(laylearn_robot PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/laylearn>)
target_link_libraries(laylearn_robot
  PUBLIC laylearn_core mujoco::mujoco
  PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
