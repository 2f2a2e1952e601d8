add_library(laylearn_robot
  # the body: model, joints, kinematics, servos
  joints.cpp
  kinematics.cpp
  model.cpp
  contact_filter.cpp
  mujoco_warnings.cpp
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
  # the senses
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

# Pictures of the scene (scene_render.hpp): MuJoCo's renderer on Mesa's software OpenGL (OSMesa,
# Debian's libosmesa6-dev). Its own library, so only what renders links Mesa.
find_path(LAYLEARN_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(LAYLEARN_OSMESA_LIBRARY OSMesa)
if(NOT LAYLEARN_OSMESA_INCLUDE_DIR OR NOT LAYLEARN_OSMESA_LIBRARY)
  message(FATAL_ERROR "OSMesa was not found: rendering needs libosmesa6-dev "
                      "(scripts/install-deps.sh installs it)")
endif()
add_library(laylearn_render scene_render.cpp)
target_include_directories(laylearn_render PRIVATE ${LAYLEARN_OSMESA_INCLUDE_DIR})
# By name, so the installed package links the consumer's own libOSMesa.
target_link_libraries(laylearn_render
  PUBLIC laylearn_robot
  PRIVATE OSMesa $<BUILD_INTERFACE:laylearn_warnings>)
