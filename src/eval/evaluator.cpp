#include "eval/evaluator.hpp"

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace laylearn {

// What the robot threads share: the batch being run and the hand-over between batches.
struct ThreadEvaluator::Pool {
  std::mutex m;
  std::condition_variable work;  // a new batch, or shutdown
  std::condition_variable done;  // a robot finished its part of the batch, or got ready
  std::uint64_t batch = 0;       // counts batches, so a robot never runs one twice
  bool shutdown = false;
  int ready = 0;  // robots that have made their worker (or failed to)
  int busy = 0;   // robots still working on the current batch
  std::exception_ptr error;

  std::span<const EvalJob> jobs;
  const JobTrialCallback* on_trial = nullptr;
  std::vector<EvalResult>* results = nullptr;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex callback_mutex;  // serialises on_trial

  void fail(std::exception_ptr e) {
    std::lock_guard lock(m);
    if (!error) error = std::move(e);
    stop.store(true);
  }
};

EvalResult EvalResult::of(const Task& task, std::vector<TrialOutcome> trials) {
  EvalResult r;
  r.trials = std::move(trials);
  r.score = task.aggregate(r.trials);
  for (const TrialOutcome& t : r.trials) r.robot_seconds += t.robot_seconds;
  return r;
}

void check_trial_count(const Task& task, const std::vector<TrialOutcome>& trials, int expected) {
  if (trials.size() != static_cast<std::size_t>(expected)) {
    throw std::logic_error("a worker of task '" + task.name() + "' returned " +
                           std::to_string(trials.size()) + " trials for " +
                           std::to_string(expected));
  }
}

ThreadEvaluator::ThreadEvaluator(const Task& task, int robots)
    : task_(task), robots_(robots), pool_(std::make_unique<Pool>()) {
  if (robots < 1) throw std::invalid_argument("ThreadEvaluator needs at least one robot");
  try {
    for (int r = 0; r < robots; ++r) threads_.emplace_back(&ThreadEvaluator::robot_loop, this);
  } catch (...) {
    stop_threads();
    throw;
  }
  std::unique_lock lock(pool_->m);
  pool_->done.wait(lock, [&] { return pool_->ready == robots_; });
  if (pool_->error) {
    const std::exception_ptr e = pool_->error;
    lock.unlock();
    stop_threads();  // a constructor that throws runs no destructor
    std::rethrow_exception(e);
  }
}

ThreadEvaluator::~ThreadEvaluator() { stop_threads(); }

void ThreadEvaluator::stop_threads() {
  {
    std::lock_guard lock(pool_->m);
    pool_->shutdown = true;
  }
  pool_->work.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void ThreadEvaluator::robot_loop() {
  Pool& p = *pool_;
  std::unique_ptr<Worker> worker;
  try {
    worker = task_.make_worker();
  } catch (...) {
    p.fail(std::current_exception());
  }
  std::uint64_t seen = 0;
  {
    std::lock_guard lock(p.m);
    ++p.ready;
  }
  p.done.notify_all();
  if (!worker) return;
  for (;;) {
    {
      std::unique_lock lock(p.m);
      p.work.wait(lock, [&] { return p.shutdown || p.batch != seen; });
      if (p.shutdown) return;
      seen = p.batch;
    }
    try {
      while (!p.stop.load()) {
        const std::size_t j = p.next.fetch_add(1);
        if (j >= p.jobs.size()) break;
        const EvalJob& job = p.jobs[j];
        const TrialCallback cb = [&](int trial, const TrialOutcome& outcome) {
          if (!*p.on_trial) return;
          std::lock_guard lock(p.callback_mutex);
          (*p.on_trial)(j, trial, outcome);
        };
        std::vector<TrialOutcome> trials = worker->evaluate(job.policy, job.trials, job.seed, cb);
        check_trial_count(task_, trials, job.trials);
        (*p.results)[j] = EvalResult::of(task_, std::move(trials));
      }
    } catch (...) {
      p.fail(std::current_exception());
    }
    {
      std::lock_guard lock(p.m);
      --p.busy;
    }
    p.done.notify_all();
  }
}

std::vector<EvalResult> ThreadEvaluator::evaluate(std::span<const EvalJob> jobs,
                                                  const JobTrialCallback& on_trial) {
  std::vector<EvalResult> results(jobs.size());
  Pool& p = *pool_;
  {
    std::unique_lock lock(p.m);
    p.jobs = jobs;
    p.on_trial = &on_trial;
    p.results = &results;
    p.next.store(0);
    p.stop.store(false);
    p.error = nullptr;
    p.busy = robots_;
    ++p.batch;
  }
  p.work.notify_all();
  std::unique_lock lock(p.m);
  p.done.wait(lock, [&] { return p.busy == 0; });
  if (p.error) std::rethrow_exception(p.error);
  return results;
}

}  // namespace laylearn
