// Task::summarise's default, on trials worked by hand: the score is aggregate(), the interval
// Wilson's for success / failure trials and Student's t otherwise, none for a single trial.
#include <gtest/gtest.h>

#include <vector>

#include "core/stats.hpp"
#include "core/task.hpp"

namespace laylearn {
namespace {

// A task whose score is the best trial, not the mean: the summary says both.
class BestOf : public Task {
 public:
  std::string name() const override { return "best_of"; }
  const ParameterSpace& space() const override { return space_; }
  std::string score_unit() const override { return "points"; }
  std::unique_ptr<Worker> make_worker() const override { return nullptr; }
  double aggregate(std::span<const TrialOutcome> trials) const override {
    double best = trials.front().value;
    for (const TrialOutcome& t : trials) best = std::max(best, t.value);
    return best;
  }

 private:
  ParameterSpace space_{{{"x", "", 0, 1, -1, 1}}};
};

std::vector<TrialOutcome> trials(const std::vector<double>& values) {
  std::vector<TrialOutcome> out;
  for (double v : values) out.push_back({v, 2.5, nlohmann::json::object()});
  return out;
}

TEST(TaskSummary, ScoreMeanAndTIntervalOfMeasuredTrials) {
  const auto j = BestOf().summarise(trials({1, 2, 3, 4, 5}));
  EXPECT_EQ(j["trials"], 5);
  EXPECT_EQ(j["score"], 5.0);  // the task's own aggregate
  EXPECT_EQ(j["score_unit"], "points");
  EXPECT_EQ(j["mean_value"], 3.0);
  // mean 3, s = 1.5811, t(0.975, 4) = 2.7764: 3 -+ 1.9632.
  EXPECT_EQ(j["ci95"]["method"], "t");
  EXPECT_NEAR(j["ci95"]["lo"].get<double>(), 1.0368, 1e-4);
  EXPECT_NEAR(j["ci95"]["hi"].get<double>(), 4.9632, 1e-4);
  EXPECT_DOUBLE_EQ(j["robot_seconds"].get<double>(), 12.5);
}

TEST(TaskSummary, SuccessesGetWilsonAndOneTrialNoInterval) {
  const auto j = BestOf().summarise(trials({1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(j["ci95"]["method"], "wilson");
  const Interval w = wilson95(3, 12);
  EXPECT_EQ(j["ci95"]["lo"].get<double>(), w.lo);
  EXPECT_EQ(j["ci95"]["hi"].get<double>(), w.hi);
  EXPECT_TRUE(BestOf().summarise(trials({0.5}))["ci95"].is_null());
  EXPECT_TRUE(BestOf().summarise(trials({1}))["ci95"].is_null());
}

// The one rule that reads a binary task's trial as a success (summaries, progress, trial logs).
TEST(TaskSummary, ATrialSucceedsWhenItsValueIsOne) {
  EXPECT_TRUE(trial_succeeded(trials({1})[0]));
  EXPECT_FALSE(trial_succeeded(trials({0})[0]));
}

}  // namespace
}  // namespace laylearn
