// `laylearn robot serve`: this program's simulated robots behind the robot protocol on standard
// input and output (docs/physical-robot.md), for the command backend and for other machines.
#include <unistd.h>

#include <cerrno>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "eval/robot_server.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn::cli {
namespace {

// The protocol owns standard output: the original descriptor is kept for it and descriptor 1 is
// pointed at standard error, so nothing any library prints can corrupt a reply.
int take_stdout_for_protocol() {
  std::cout.flush();
  const int fd = ::dup(1);
  if (fd < 0 || ::dup2(2, 1) < 0) throw std::runtime_error("cannot set up standard output");
  return fd;
}

void write_all(int fd, const std::string& line) {
  const std::string data = line + '\n';
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    // The host is gone: nobody is left to serve.
    if (n <= 0) throw std::runtime_error("robot serve: standard output closed");
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void add_robot_serve_command(CLI::App& app) {
  CLI::App* robot = app.get_subcommand("robot");
  auto* cmd = robot->add_subcommand(
      "serve",
      "Serve evaluations of any task on standard input/output, in the robot protocol "
      "(docs/physical-robot.md); logs go to standard error");
  auto name = std::make_shared<std::string>();
  cmd->add_option("--name", *name, "The robot's name in its hello (default: laylearn-sim-PID)");
  cmd->callback([name] {
    const std::string robot_name =
        name->empty() ? "laylearn-sim-" + std::to_string(::getpid()) : *name;
    const int out = take_stdout_for_protocol();
    RobotServer server(&make_task, task_names(), robot_name);
    serve_robot_stream(server, std::cin, [out](const std::string& line) { write_all(out, line); });
    ::close(out);
  });
}

}  // namespace laylearn::cli
