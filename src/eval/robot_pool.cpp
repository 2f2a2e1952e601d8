#include "eval/robot_pool.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace laylearn {

// One caller's jobs in flight.
struct RobotPool::Batch {
  std::uint64_t id = 0;  // unique for the pool's lifetime, unlike the address
  const Task* task = nullptr;
  std::span<const EvalJob> jobs;
  const JobTrialCallback* on_trial = nullptr;
  std::vector<EvalResult> results;
  std::size_t unfinished = 0;  // queued or running
  std::exception_ptr error;
  std::mutex callback_mutex;
  std::condition_variable done;
};

RobotPool::RobotPool(int robots) {
  if (robots < 1) throw std::invalid_argument("RobotPool needs at least one robot");
  try {
    for (int r = 0; r < robots; ++r) threads_.emplace_back(&RobotPool::robot_loop, this);
  } catch (...) {
    {
      std::lock_guard lock(m_);
      shutdown_ = true;
    }
    work_.notify_all();
    for (std::thread& t : threads_) t.join();
    throw;
  }
}

RobotPool::~RobotPool() {
  {
    std::lock_guard lock(m_);
    shutdown_ = true;
  }
  work_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

std::vector<EvalResult> RobotPool::evaluate(const Task& task, std::span<const EvalJob> jobs,
                                            const JobTrialCallback& on_trial) {
  Batch b;
  b.task = &task;
  b.jobs = jobs;
  b.on_trial = &on_trial;
  b.results.resize(jobs.size());
  if (jobs.empty()) return {};
  std::unique_lock lock(m_);
  b.id = ++batches_started_;
  live_.insert(b.id);
  b.unfinished = jobs.size();
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    // Longest first: a job goes before every waiting job with fewer trials.
    const auto at = std::find_if(queue_.begin(), queue_.end(), [&](const Pending& p) {
      return p.batch->jobs[p.job].trials < jobs[j].trials;
    });
    queue_.insert(at, Pending{&b, j});
  }
  work_.notify_all();
  b.done.wait(lock, [&] { return b.unfinished == 0; });
  live_.erase(b.id);
  if (b.error) std::rethrow_exception(b.error);
  return std::move(b.results);
}

void RobotPool::robot_loop() {
  // The workers this robot made, by the batch they serve: a worker runs its batch's next jobs on
  // this robot, and is destroyed here, on the thread that made it, once its batch is over.
  std::vector<std::pair<std::uint64_t, std::unique_ptr<Worker>>> made;
  const auto made_for = [&](std::uint64_t id) {
    return std::find_if(made.begin(), made.end(), [&](const auto& w) { return w.first == id; });
  };
  for (;;) {
    Pending p{};
    std::vector<std::unique_ptr<Worker>> over;  // of batches that have returned
    {
      std::unique_lock lock(m_);
      work_.wait(lock, [&] { return shutdown_ || !queue_.empty(); });
      if (queue_.empty()) return;  // shut down with nothing left
      p = queue_.front();
      queue_.pop_front();
      for (auto it = made.begin(); it != made.end();) {
        if (live_.contains(it->first)) {
          ++it;
        } else {
          over.push_back(std::move(it->second));
          it = made.erase(it);
        }
      }
    }
    over.clear();
    Batch& b = *p.batch;
    std::exception_ptr error;
    try {
      const EvalJob& job = b.jobs[p.job];
      const TrialCallback cb = [&](int trial, const TrialOutcome& outcome) {
        if (!*b.on_trial) return;
        std::lock_guard guard(b.callback_mutex);
        (*b.on_trial)(p.job, trial, outcome);
      };
      auto at = made_for(b.id);
      if (at == made.end()) {
        made.emplace_back(b.id, b.task->make_worker());
        at = std::prev(made.end());
      }
      std::vector<TrialOutcome> trials = at->second->evaluate(job.policy, job.trials, job.seed, cb);
      check_trial_count(*b.task, trials, job.trials);
      b.results[p.job] = EvalResult::of(*b.task, std::move(trials));
    } catch (...) {
      error = std::current_exception();
      if (const auto at = made_for(b.id); at != made.end()) made.erase(at);  // not reused
    }
    std::lock_guard lock(m_);
    if (error && !b.error) {
      b.error = error;
      // This caller's jobs that have not started are dropped.
      const auto before = queue_.size();
      std::erase_if(queue_, [&](const Pending& q) { return q.batch == &b; });
      b.unfinished -= before - queue_.size();
    }
    if (--b.unfinished == 0) b.done.notify_all();
  }
}

}  // namespace laylearn
