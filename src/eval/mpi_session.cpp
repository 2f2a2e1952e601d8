#include "eval/mpi_session.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <stdexcept>

namespace laylearn {
namespace {

MpiSession* g_session = nullptr;

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// MPI_Probe spins on a core while it waits; robots often share cores with the learner (and
// each other), so waiting polls with a short, growing sleep instead (at most 0.2 ms late).
MPI_Status wait_for(int source, int tag) {
  MPI_Status status;
  int flag = 0;
  for (int pause_us = 1;; pause_us = std::min(2 * pause_us, 200)) {
    check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (flag) return status;
    std::this_thread::sleep_for(std::chrono::microseconds(pause_us));
  }
}

}  // namespace

bool MpiSession::launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr; }

MpiSession* MpiSession::current() { return g_session; }

MpiSession::MpiSession() {
  if (g_session) throw std::logic_error("one MPI session per process");
  check(MPI_Init(nullptr, nullptr), "MPI_Init");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  g_session = this;
}

MpiSession::~MpiSession() {
  if (rank_ == 0) {
    // Robots that never said hello are waiting for a request or stop all the same.
    for (int r = 1; r < size_; ++r) send(r, MpiTag::shutdown, "");
  }
  MPI_Finalize();
  g_session = nullptr;
}

void MpiSession::send(int rank, MpiTag tag, const std::string& text) {
  check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, rank, static_cast<int>(tag),
                 MPI_COMM_WORLD),
        "MPI_Send");
}

std::pair<int, std::string> MpiSession::receive_any(MpiTag tag) {
  const MPI_Status status = wait_for(MPI_ANY_SOURCE, static_cast<int>(tag));
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, static_cast<int>(tag),
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  return {status.MPI_SOURCE, std::move(text)};
}

const std::vector<HelloMessage>& MpiSession::hellos() {
  if (!hellos_) {
    std::vector<HelloMessage> h(static_cast<std::size_t>(size_ > 1 ? size_ - 1 : 0));
    for (int i = 1; i < size_; ++i) {
      auto [rank, text] = receive_any(MpiTag::hello);
      h[static_cast<std::size_t>(rank - 1)] = parse_hello(text);
    }
    hellos_ = std::move(h);
  }
  return *hellos_;
}

void MpiSession::serve(RobotServer& server) {
  send(0, MpiTag::hello, to_line(server.hello()));
  for (;;) {
    const MPI_Status status = wait_for(0, MPI_ANY_TAG);
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string text(static_cast<std::size_t>(count), '\0');
    check(MPI_Recv(text.data(), count, MPI_CHAR, 0, status.MPI_TAG, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE),
          "MPI_Recv");
    if (status.MPI_TAG == static_cast<int>(MpiTag::shutdown)) return;
    server.handle(text, [&](const std::string& line) { send(0, MpiTag::reply, line); });
  }
}

}  // namespace laylearn
