find_package(MPI REQUIRED COMPONENTS CXX)
add_library(laylearn_eval
  backend.cpp
  command_evaluator.cpp
  evaluator.cpp
  measurement.cpp
  mpi_evaluator.cpp
  mpi_session.cpp
  robot_process.cpp
  robot_pool.cpp
  robot_protocol.cpp
  robot_server.cpp)
target_link_libraries(laylearn_eval PUBLIC laylearn_core Threads::Threads PRIVATE MPI::MPI_CXX $<BUILD_INTERFACE:laylearn_warnings>)
