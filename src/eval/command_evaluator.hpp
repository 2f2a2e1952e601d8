// The command backend: each robot is a child process speaking the robot protocol
// (docs/physical-robot.md) on its standard input and output.
#pragma once

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "eval/evaluator.hpp"
#include "eval/robot_protocol.hpp"

namespace laylearn {

struct CommandOptions {
  std::string command;                   // a shell command line; one process per robot
  double evaluation_time_limit_s = 600;  // one evaluation (all its trials), from the request
  double start_time_limit_s = 120;       // from starting the process to its hello
  int tries = 3;                         // times one evaluation is run before the run stops
};

// A robot failed an evaluation on every try: the run stops (exit status 1, not bad input).
class RobotFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// R robot processes, started when the evaluator is built (each must say hello and list the task)
// and kept across batches. A robot takes the next unstarted evaluation when it finishes one. A
// robot that exits, sends a malformed line or an error, or does not finish an evaluation within
// the time limit is killed and started again, and the evaluation is run again from its start;
// after `tries` failed runs of one evaluation, the other robots finish what they are on and
// evaluate() throws RobotFailure naming the robot and each failure. An evaluation's trials are
// handed to on_trial only when the evaluation is complete, so retried attempts never reach the
// trial log. Restarts are reported on `notes` (may be null).
class CommandEvaluator final : public Evaluator {
 public:
  CommandEvaluator(const Task& task, RemoteTask remote, int robots, CommandOptions options,
                   std::ostream* notes);
  ~CommandEvaluator() override;
  CommandEvaluator(const CommandEvaluator&) = delete;
  CommandEvaluator& operator=(const CommandEvaluator&) = delete;

  std::vector<EvalResult> evaluate(std::span<const EvalJob> jobs,
                                   const JobTrialCallback& on_trial) override;
  int robots() const override { return static_cast<int>(slots_.size()); }

 private:
  struct Slot;
  struct Batch;
  void start(Slot& slot);
  EvalResult run_once(Slot& slot, const EvalJob& job);
  void robot_loop(Slot& slot, Batch& batch);
  void note(const std::string& line);

  const Task& task_;
  RemoteTask remote_;
  CommandOptions options_;
  std::ostream* notes_;
  std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace laylearn
