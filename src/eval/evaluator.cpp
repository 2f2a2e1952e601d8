#include "eval/evaluator.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace laylearn {

ThreadEvaluator::ThreadEvaluator(const Task& task, int robots) : task_(task) {
  if (robots < 1) throw std::invalid_argument("ThreadEvaluator needs at least one robot");
  for (int r = 0; r < robots; ++r) workers_.push_back(task.make_worker());
}

std::vector<EvalResult> ThreadEvaluator::evaluate(std::span<const EvalJob> jobs,
                                                  const JobTrialCallback& on_trial) {
  std::vector<EvalResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex callback_mutex;  // serialises on_trial
  std::mutex error_mutex;
  std::exception_ptr error;

  auto robot = [&](Worker& worker) {
    try {
      while (!stop.load()) {
        const std::size_t j = next.fetch_add(1);
        if (j >= jobs.size()) break;
        const EvalJob& job = jobs[j];
        TrialCallback cb = [&](int trial, const TrialOutcome& outcome) {
          if (!on_trial) return;
          std::lock_guard lock(callback_mutex);
          on_trial(j, trial, outcome);
        };
        EvalResult r;
        r.trials = worker.evaluate(job.policy, job.trials, job.seed, cb);
        if (r.trials.size() != static_cast<std::size_t>(job.trials)) {
          throw std::logic_error("a worker of task '" + task_.name() + "' returned " +
                                 std::to_string(r.trials.size()) + " trials for " +
                                 std::to_string(job.trials));
        }
        r.score = task_.aggregate(r.trials);
        for (const TrialOutcome& t : r.trials) r.robot_seconds += t.robot_seconds;
        results[j] = std::move(r);
      }
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      stop.store(true);
    }
  };

  // One robot needs no thread of its own; the calling thread drives it.
  if (workers_.size() == 1) {
    robot(*workers_[0]);
  } else {
    std::vector<std::jthread> threads;
    for (auto& w : workers_) threads.emplace_back(robot, std::ref(*w));
  }  // the jthreads join here
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace laylearn
