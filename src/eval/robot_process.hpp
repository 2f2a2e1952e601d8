// One robot process of the command backend: a shell command line started as a child whose
// standard input and output are one end of a socket pair (so writing to a robot that died is an
// error, not a SIGPIPE), in its own process group (so a wrapper script's children die with it).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>

namespace laylearn {

class RobotProcess {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RobotProcess(const std::string& command);  // runs `/bin/sh -c command`
  ~RobotProcess();                                    // kills the process group and reaps the child
  RobotProcess(const RobotProcess&) = delete;
  RobotProcess& operator=(const RobotProcess&) = delete;

  // False when the robot is gone (the line is lost).
  bool write_line(const std::string& line);
  // The next line (without its newline); nullopt at end of output or when `deadline` passes
  // (timed_out() tells which). Lines longer than 64 MiB are cut off and end the output.
  std::optional<std::string> read_line(Clock::time_point deadline);
  bool timed_out() const { return timed_out_; }
  // Reaps the child and says how it ended. Graceful: ends its input and gives it 0.2 s to exit
  // first; otherwise it is killed at once. Either way its process group is killed after.
  std::string finish(bool graceful = true);
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string buffer_;
  bool eof_ = false;
  bool timed_out_ = false;
  std::optional<std::string> ended_;
};

}  // namespace laylearn
