// R robots shared by evaluations that run at the same time: the independent layers of a stack,
// the reproduction's stacks and its evaluations (docs/evaluator.md, "A shared pool"). Each
// robot thread takes the next waiting job of any caller, longest first (the job with the most
// trials), and runs it on the worker it made for that caller's batch (made at the batch's first
// job on that robot, reused for its next ones, destroyed on that robot once the batch has
// returned), so a job's result depends on the job alone (Worker::evaluate is a pure function of
// policy, trials and seed), whatever ran where, before or beside it. One slow evaluation no
// longer leaves the other robots idle while other work is waiting.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <set>
#include <span>
#include <thread>
#include <vector>

#include "eval/evaluator.hpp"

namespace laylearn {

class RobotPool {
 public:
  explicit RobotPool(int robots);  // robots >= 1
  ~RobotPool();
  RobotPool(const RobotPool&) = delete;
  RobotPool& operator=(const RobotPool&) = delete;

  int robots() const { return static_cast<int>(threads_.size()); }
  // Runs one task's jobs and returns their results in job order; blocks until they are done. May
  // be called from several threads at once. on_trial calls of one call are made one at a time.
  // An exception from a worker or from on_trial lets this call's other started jobs finish,
  // drops its unstarted ones and is rethrown here; other callers are not affected.
  std::vector<EvalResult> evaluate(const Task& task, std::span<const EvalJob> jobs,
                                   const JobTrialCallback& on_trial);

 private:
  struct Batch;
  struct Pending {
    Batch* batch;
    std::size_t job;
  };
  void robot_loop();

  std::mutex m_;
  std::condition_variable work_;
  std::deque<Pending> queue_;  // kept ordered: most trials first, then first come
  std::uint64_t batches_started_ = 0;
  std::set<std::uint64_t> live_;  // the ids of the batches not yet returned
  bool shutdown_ = false;
  std::vector<std::thread> threads_;
};

// One task's evaluator over a shared pool.
class PoolEvaluator final : public Evaluator {
 public:
  PoolEvaluator(RobotPool& pool, const Task& task) : pool_(pool), task_(task) {}
  std::vector<EvalResult> evaluate(std::span<const EvalJob> jobs,
                                   const JobTrialCallback& on_trial) override {
    return pool_.evaluate(task_, jobs, on_trial);
  }
  int robots() const override { return pool_.robots(); }

 private:
  RobotPool& pool_;
  const Task& task_;
};

}  // namespace laylearn
