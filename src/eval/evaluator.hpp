// Running a batch of policies' trials on R robots at once.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/parameter_space.hpp"
#include "core/seed.hpp"
#include "core/task.hpp"

namespace laylearn {

// One policy to evaluate: `trials` trials, trial k seeded from seed.child(k) (by the worker).
struct EvalJob {
  Policy policy;
  int trials = 1;
  Seed seed{0};
};

struct EvalResult {
  std::vector<TrialOutcome> trials;
  double score = 0;          // the task's aggregate of the trials
  double robot_seconds = 0;  // summed over the trials, in trial order
};

// Called as each trial finishes: (index of the job in the batch, trial index, outcome).
using JobTrialCallback = std::function<void(std::size_t job, int trial, const TrialOutcome&)>;

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Results in job order, identical whatever the number of robots. on_trial calls are made one
  // at a time (never concurrently), in the order trials finish.
  virtual std::vector<EvalResult> evaluate(std::span<const EvalJob> jobs,
                                           const JobTrialCallback& on_trial) = 0;
  virtual int robots() const = 0;
};

// R robots on R threads. Each robot is one Worker made once by the task and reused for every
// batch; a robot takes the next unstarted job when it finishes one. An exception thrown by a
// worker (or by on_trial) stops the other robots after their current job and is rethrown.
class ThreadEvaluator final : public Evaluator {
 public:
  ThreadEvaluator(const Task& task, int robots);  // robots >= 1
  std::vector<EvalResult> evaluate(std::span<const EvalJob> jobs,
                                   const JobTrialCallback& on_trial) override;
  int robots() const override { return static_cast<int>(workers_.size()); }

 private:
  const Task& task_;
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace laylearn
