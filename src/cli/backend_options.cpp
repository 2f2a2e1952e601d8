#include "cli/backend_options.hpp"

#include <string>

#include "eval/robot_server.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn::cli {

void add_backend_options(CLI::App& cmd, BackendOverride& into) {
  cmd.add_option("--backend", into.backend,
                 "How trials reach robots: threads, command or mpi (docs/evaluator.md)");
  cmd.add_option("--robot-command", into.robot_command,
                 "command backend: the shell command that starts one robot, run through /bin/sh "
                 "-c as code (default: this program's `robot serve`)");
  cmd.add_option("--robot-time-limit", into.robot_time_limit_s,
                 "command backend: seconds one evaluation may take before its robot is "
                 "restarted");
  cmd.add_option("--robot-tries", into.robot_tries,
                 "command backend: runs of one evaluation before the command stops");
}

std::unique_ptr<MpiSession> start_mpi(bool& served) {
  served = false;
  // Started without mpirun, `--backend mpi` is refused as bad input (make_evaluator).
  if (!MpiSession::launched_by_mpirun()) return nullptr;
  auto mpi = std::make_unique<MpiSession>();
  if (mpi->rank() == 0) return mpi;
  RobotServer server(&make_task, task_names(), "laylearn-mpi-rank-" + std::to_string(mpi->rank()));
  mpi->serve(server);
  served = true;
  return nullptr;
}

}  // namespace laylearn::cli
