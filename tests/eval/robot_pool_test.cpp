// RobotPool (eval/robot_pool.hpp): robots shared by evaluations that run at once give every job
// the result it gets alone, run the longest waiting job first, keep every robot busy while any
// caller has work waiting, keep one caller's failure its own, and make a worker per robot and
// batch, not per job.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/rng.hpp"
#include "eval/robot_pool.hpp"

namespace laylearn {
namespace {

// Trials are a pure function of (policy, seed child k). x[0] < 0 throws; x[1] is the sleep of
// each trial (ms). It counts the jobs running at once.
class CountingTask final : public Task {
 public:
  std::string name() const override { return "counting"; }
  const ParameterSpace& space() const override { return space_; }
  std::string score_unit() const override { return "units"; }
  std::unique_ptr<Worker> make_worker() const override { return std::make_unique<W>(*this); }
  mutable std::atomic<int> running{0}, most_at_once{0};
  // Workers made, destroyed, and destroyed on another thread than the one that made them.
  mutable std::atomic<int> made{0}, destroyed{0}, destroyed_elsewhere{0};
  int rendezvous = 0;  // a job waits (up to 10 s) until this many jobs run at once

 private:
  class W final : public Worker {
   public:
    explicit W(const CountingTask& t) : t_(t) { ++t_.made; }
    ~W() override {
      ++t_.destroyed;
      if (std::this_thread::get_id() != maker_) ++t_.destroyed_elsewhere;
    }
    W(const W&) = delete;
    W& operator=(const W&) = delete;
    std::vector<TrialOutcome> evaluate(const Policy& p, int trials, const Seed& seed,
                                       const TrialCallback& cb) override {
      const int now = ++t_.running;
      int seen = t_.most_at_once.load();
      while (now > seen && !t_.most_at_once.compare_exchange_weak(seen, now)) {
      }
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (t_.running.load() < t_.rendezvous && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::vector<TrialOutcome> out;
      for (int k = 0; k < trials; ++k) {
        std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(p[1])));
        if (p[0] < 0) {
          --t_.running;
          throw std::runtime_error("robot fell over");
        }
        Rng rng(seed.child(static_cast<std::uint64_t>(k)));
        TrialOutcome t{p[0] + rng.uniform01(), 0.5, {}};
        if (cb) cb(k, t);
        out.push_back(t);
      }
      --t_.running;
      return out;
    }

   private:
    const CountingTask& t_;
    const std::thread::id maker_ = std::this_thread::get_id();
  };
  ParameterSpace space_{{{"x", "", 0, 1, -100, 100}, {"sleep_ms", "", 0, 1, 0, 1000}}};
};

std::vector<EvalJob> jobs(int n, double sleep_ms = 0, int trials = 3) {
  std::vector<EvalJob> out;
  for (int j = 0; j < n; ++j) out.push_back({Eigen::Vector2d(j, sleep_ms), trials, Seed(100 + j)});
  return out;
}

std::vector<double> values(const std::vector<EvalResult>& r) {
  std::vector<double> v;
  for (const EvalResult& e : r)
    for (const TrialOutcome& t : e.trials) v.push_back(t.value);
  return v;
}

TEST(RobotPool, GivesTheResultsOfTheThreadEvaluatorWhateverTheRobots) {
  CountingTask task;
  const auto batch = jobs(7);
  ThreadEvaluator alone(task, 1);
  const auto expected = values(alone.evaluate(batch, nullptr));
  for (int robots : {1, 2, 5}) {
    RobotPool pool(robots);
    const auto got = pool.evaluate(task, batch, nullptr);
    EXPECT_EQ(values(got), expected) << robots << " robots";
    EXPECT_DOUBLE_EQ(got[3].robot_seconds, 1.5);
  }
}

// A worker is made at a batch's first job on a robot and runs that batch's next jobs there (its
// MuJoCo data made per robot and batch, not per job), and is destroyed on the robot that made it.
TEST(RobotPool, MakesAWorkerPerRobotAndBatchAndDestroysItWhereItWasMade) {
  CountingTask task;
  {
    RobotPool pool(2);
    pool.evaluate(task, jobs(9, 1), nullptr);
    EXPECT_GE(task.made.load(), 1);
    EXPECT_LE(task.made.load(), 2) << "9 jobs on 2 robots";
    const int first = task.made.load();
    pool.evaluate(task, jobs(9, 1), nullptr);  // another batch: its own workers
    EXPECT_GE(task.made.load(), first + 1);
    EXPECT_LE(task.made.load(), first + 2);
  }
  EXPECT_EQ(task.destroyed.load(), task.made.load()) << "none left when the pool is gone";
  EXPECT_EQ(task.destroyed_elsewhere.load(), 0);
}

TEST(RobotPool, CallersAtOnceGetTheirOwnResultsAndShareTheRobots) {
  CountingTask task, other;
  const auto a = jobs(4, 20), b = jobs(3, 20);
  ThreadEvaluator alone(task, 1);
  const auto want_a = values(alone.evaluate(a, nullptr));
  const auto want_b = values(alone.evaluate(b, nullptr));
  RobotPool pool(2);
  std::vector<double> got_a, got_b;
  // Two callers of one job each on two robots: the jobs run at the same time (each waits for
  // the other to start; a pool that ran one caller at a time would leave the count at 1).
  CountingTask meet;
  meet.rendezvous = 2;
  std::thread t1([&] { got_a = values(pool.evaluate(meet, std::span(a).first(1), nullptr)); });
  std::thread t2([&] { got_b = values(pool.evaluate(meet, std::span(b).first(1), nullptr)); });
  t1.join();
  t2.join();
  EXPECT_EQ(got_a, std::vector<double>(want_a.begin(), want_a.begin() + 3));
  EXPECT_EQ(got_b, std::vector<double>(want_b.begin(), want_b.begin() + 3));
  EXPECT_EQ(meet.most_at_once.load(), 2) << "the two callers' jobs ran at the same time";
  std::thread t3([&] { got_a = values(pool.evaluate(task, a, nullptr)); });
  std::thread t4([&] { got_b = values(pool.evaluate(other, b, nullptr)); });
  t3.join();
  t4.join();
  EXPECT_EQ(got_a, want_a);
  EXPECT_EQ(got_b, want_b);
}

TEST(RobotPool, RunsTheLongestWaitingJobFirst) {
  CountingTask task;
  RobotPool pool(1);
  std::vector<EvalJob> batch = {{Eigen::Vector2d(0, 0), 1, Seed(1)},
                                {Eigen::Vector2d(1, 0), 5, Seed(2)},
                                {Eigen::Vector2d(2, 0), 3, Seed(3)},
                                {Eigen::Vector2d(3, 0), 5, Seed(4)}};
  std::vector<std::size_t> order;
  const JobTrialCallback record = [&](std::size_t job, int trial, const TrialOutcome&) {
    if (trial == 0) order.push_back(job);
  };
  pool.evaluate(task, batch, record);
  // 5, 5 (first come first), 3, 1 trials.
  EXPECT_EQ(order, (std::vector<std::size_t>{1, 3, 2, 0}));
}

TEST(RobotPool, OneCallersFailureIsItsOwn) {
  CountingTask task;
  RobotPool pool(2);
  auto bad = jobs(6, 5);
  bad[2].policy[0] = -1;
  const auto good = jobs(5, 5);
  ThreadEvaluator alone(task, 1);
  const auto want = values(alone.evaluate(good, nullptr));
  std::vector<double> got;
  std::thread ok([&] { got = values(pool.evaluate(task, good, nullptr)); });
  EXPECT_THROW(pool.evaluate(task, bad, nullptr), std::runtime_error);
  ok.join();
  EXPECT_EQ(got, want);
  // The pool still works afterwards.
  EXPECT_EQ(values(pool.evaluate(task, good, nullptr)), want);
}

}  // namespace
}  // namespace laylearn
