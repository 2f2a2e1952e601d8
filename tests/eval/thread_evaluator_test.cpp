#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "core/rng.hpp"
#include "eval/evaluator.hpp"

namespace laylearn {
namespace {

// A task whose trial values are a pure function of (policy, seed child k). Policies with x[0] < 0
// throw; x[1] is how long each trial sleeps (ms), to steer the scheduling.
class ProbeTask final : public Task {
 public:
  std::string name() const override { return "probe"; }
  const ParameterSpace& space() const override { return space_; }
  std::string score_unit() const override { return "units"; }
  std::unique_ptr<Worker> make_worker() const override {
    const int id = workers_made++;
    if (id == fail_making) throw std::runtime_error("no robot " + std::to_string(id));
    return std::make_unique<ProbeWorker>(id);
  }
  mutable std::atomic<int> workers_made{0};
  int fail_making = -1;

 private:
  class ProbeWorker final : public Worker {
   public:
    explicit ProbeWorker(int id) : id_(id) {}
    std::vector<TrialOutcome> evaluate(const Policy& p, int trials, const Seed& seed,
                                       const TrialCallback& cb) override {
      if (p[0] < 0) throw std::runtime_error("robot fell over");
      std::vector<TrialOutcome> out;
      for (int k = 0; k < trials; ++k) {
        std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(p[1])));
        Rng rng(seed.child(static_cast<std::uint64_t>(k)));
        TrialOutcome t{p[0] + rng.uniform01(), 0.5, {}};
        if (cb) cb(k, t);
        t.detail = {{"robot", id_}};
        out.push_back(t);
      }
      return out;
    }

   private:
    int id_;
  };
  ParameterSpace space_{{{"x", "", 0, 1, -100, 100}, {"sleep_ms", "", 0, 1, 0, 1000}}};
};

std::vector<EvalJob> jobs(int n, double sleep_ms = 0) {
  std::vector<EvalJob> out;
  for (int j = 0; j < n; ++j) out.push_back({Eigen::Vector2d(j, sleep_ms), 3, Seed(100 + j)});
  return out;
}

std::vector<double> values(const std::vector<EvalResult>& r) {
  std::vector<double> out;
  for (const auto& e : r)
    for (const auto& t : e.trials) out.push_back(t.value);
  return out;
}

TEST(ThreadEvaluator, ResultsComeInJobOrderAndAreTheSameForAnyNumberOfRobots) {
  ProbeTask task;
  const auto batch = jobs(9, 1);
  ThreadEvaluator one(task, 1);
  const auto r1 = one.evaluate(batch, nullptr);
  ASSERT_EQ(r1.size(), 9u);
  for (std::size_t j = 0; j < r1.size(); ++j) {
    ASSERT_EQ(r1[j].trials.size(), 3u);
    Rng rng(Seed(100 + j).child(0));
    EXPECT_EQ(r1[j].trials[0].value, double(j) + rng.uniform01());
    EXPECT_DOUBLE_EQ(r1[j].score, task.aggregate(r1[j].trials));
    EXPECT_EQ(r1[j].robot_seconds, 1.5);
  }
  for (int robots : {2, 3, 8}) {
    ThreadEvaluator many(task, robots);
    EXPECT_EQ(values(many.evaluate(batch, nullptr)), values(r1)) << robots << " robots";
  }
}

TEST(ThreadEvaluator, WorkersAreMadeOnceAndReused) {
  ProbeTask task;
  ThreadEvaluator ev(task, 3);
  EXPECT_EQ(ev.robots(), 3);
  for (int i = 0; i < 4; ++i) ev.evaluate(jobs(5), nullptr);
  EXPECT_EQ(task.workers_made.load(), 3);
}

TEST(ThreadEvaluator, AFailureToMakeARobotReachesTheCaller) {
  ProbeTask task;
  task.fail_making = 2;
  try {
    ThreadEvaluator ev(task, 4);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "no robot 2");
  }
  EXPECT_EQ(task.workers_made.load(), 4);
}

TEST(ThreadEvaluator, AnEmptyBatchGivesNoResults) {
  ProbeTask task;
  ThreadEvaluator ev(task, 2);
  EXPECT_TRUE(ev.evaluate({}, nullptr).empty());
}

TEST(ThreadEvaluator, ReportsEveryTrialOneCallAtATime) {
  ProbeTask task;
  ThreadEvaluator ev(task, 4);
  std::atomic<int> inside{0};
  int calls = 0, overlaps = 0;
  std::vector<int> per_job(8, 0);
  ev.evaluate(jobs(8, 2), [&](std::size_t job, int trial, const TrialOutcome&) {
    if (inside.fetch_add(1) != 0) ++overlaps;
    std::this_thread::sleep_for(std::chrono::microseconds(300));
    EXPECT_EQ(trial, per_job[job]);  // a job's trials arrive in order
    ++per_job[job];
    ++calls;
    inside.fetch_sub(1);
  });
  EXPECT_EQ(calls, 24);
  EXPECT_EQ(overlaps, 0);
}

TEST(ThreadEvaluator, HandsOutJobsDynamically) {
  // Job 0 takes 3 x 150 ms; the six others take no time: the second robot runs all of them.
  ProbeTask task;
  ThreadEvaluator ev(task, 2);
  std::vector<EvalJob> batch = jobs(7);
  batch[0].policy[1] = 150;
  const auto r = ev.evaluate(batch, nullptr);
  const int slow_robot = r[0].trials[0].detail["robot"];
  for (std::size_t j = 1; j < r.size(); ++j)
    EXPECT_NE(int(r[j].trials[0].detail["robot"]), slow_robot) << j;
}

TEST(ThreadEvaluator, AWorkersExceptionReachesTheCallerAfterTheOthersStop) {
  ProbeTask task;
  for (int robots : {1, 2, 4}) {
    ThreadEvaluator ev(task, robots);
    auto batch = jobs(10, 1);
    batch[3].policy[0] = -1;
    EXPECT_THROW(
        try { ev.evaluate(batch, nullptr); } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "robot fell over");
          throw;
        },
        std::runtime_error);
    // The evaluator is still usable afterwards.
    EXPECT_EQ(ev.evaluate(jobs(2), nullptr).size(), 2u);
  }
}

TEST(ThreadEvaluator, AnExceptionFromTheCallbackIsPropagatedToo) {
  ProbeTask task;
  ThreadEvaluator ev(task, 2);
  EXPECT_THROW(ev.evaluate(jobs(6),
                           [](std::size_t job, int, const TrialOutcome&) {
                             if (job == 4) throw std::runtime_error("disk full");
                           }),
               std::runtime_error);
}

}  // namespace
}  // namespace laylearn
