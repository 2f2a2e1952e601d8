# The field's geometry (docs/architecture.md): the walls in millimetres, apart from the robot.
add_library(laylearn_field geometry.cpp)
target_include_directories(laylearn_field PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/laylearn>)
target_link_libraries(laylearn_field PUBLIC laylearn_core PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
