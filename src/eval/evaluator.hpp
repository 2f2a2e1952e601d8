// Running a batch of policies' trials on R robots at once.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <thread>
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
  // The same evaluation: the same policy values, trial count and seed, hence the same trials.
  bool operator==(const EvalJob& o) const {
    return trials == o.trials && seed == o.seed && policy.size() == o.policy.size() &&
           policy == o.policy;
  }
};

struct EvalResult {
  std::vector<TrialOutcome> trials;
  double score = 0;          // the task's aggregate of the trials
  double robot_seconds = 0;  // summed over the trials, in trial order

  // The one way every backend makes an evaluation's result from its trials: the task's
  // aggregate and the robot time summed in trial order.
  static EvalResult of(const Task& task, std::vector<TrialOutcome> trials);
};

// A worker that returned other than the `expected` number of trials is a bug in its task:
// std::logic_error naming the task.
void check_trial_count(const Task& task, const std::vector<TrialOutcome>& trials, int expected);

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

// R robots on R threads. Each robot is one Worker, made by the task on the robot's own thread
// when the evaluator is built; thread and worker live as long as the evaluator and run every
// batch (a simulator or camera context may be bound to the thread that made it). A robot takes
// the next unstarted job whenever it finishes one. An exception thrown by a worker (or by
// on_trial) lets the other robots finish their current job, then stops them and is rethrown.
// evaluate() runs one batch at a time: it is not to be called from two threads at once.
class ThreadEvaluator final : public Evaluator {
 public:
  ThreadEvaluator(const Task& task, int robots);  // robots >= 1; rethrows make_worker's errors
  ~ThreadEvaluator() override;
  ThreadEvaluator(const ThreadEvaluator&) = delete;
  ThreadEvaluator& operator=(const ThreadEvaluator&) = delete;

  std::vector<EvalResult> evaluate(std::span<const EvalJob> jobs,
                                   const JobTrialCallback& on_trial) override;
  int robots() const override { return robots_; }

 private:
  struct Pool;
  void robot_loop();
  void stop_threads();

  const Task& task_;
  int robots_;
  std::unique_ptr<Pool> pool_;
  std::vector<std::thread> threads_;
};

}  // namespace laylearn
