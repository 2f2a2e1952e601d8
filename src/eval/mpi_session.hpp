// MPI for the mpi backend (OpenMPI): rank 0 runs the learner, every other rank is a robot that
// serves evaluations. Only this file and mpi_session.cpp / mpi_evaluator.cpp touch MPI; MPI is
// initialised only when a session is made, so the other backends never need mpirun.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "eval/robot_protocol.hpp"
#include "eval/robot_server.hpp"

namespace laylearn {

// Message tags: requests and shutdown go to robots, hellos and replies come back.
enum class MpiTag : int { hello = 1, request = 2, reply = 3, shutdown = 4 };

class MpiSession {
 public:
  // True when this process was started by OpenMPI's mpirun (OMPI_COMM_WORLD_SIZE is set).
  static bool launched_by_mpirun();
  MpiSession();   // MPI_Init; one session per process
  ~MpiSession();  // rank 0 tells every robot rank to stop; then MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  static MpiSession* current();  // the session of this process, if one was made

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0: every robot rank's hello (ranks 1..size-1 in order), received once.
  const std::vector<HelloMessage>& hellos();
  void send(int rank, MpiTag tag, const std::string& text);
  // Blocks for the next message with `tag` from any rank: (rank, text).
  std::pair<int, std::string> receive_any(MpiTag tag);

  // A robot rank: says hello, then runs requests until rank 0 says stop.
  void serve(RobotServer& server);

 private:
  int rank_ = 0;
  int size_ = 1;
  std::optional<std::vector<HelloMessage>> hellos_;
};

}  // namespace laylearn
