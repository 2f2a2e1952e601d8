#include "runs/progress_estimate.hpp"

#include <gtest/gtest.h>

#include "core/duration.hpp"

namespace laylearn {
namespace {

// An iteration budget: 3 of 10 iterations done with 24 trials (8 a batch), the final
// evaluation's 12 to come; this process ran all 24 in 6 s (0.25 s a trial).
ProgressCounts iterations_budget() {
  return {.iterations = 3,
          .iterations_budget = 10,
          .trials = 24,
          .trials_budget = std::nullopt,
          .final_trials = 12,
          .session_trials = 24,
          .session_wall_seconds = 6};
}

TEST(ProgressEstimate, AnIterationBudgetPlansTheMeanBatchForEachIterationToGo) {
  const ProgressCounts c = iterations_budget();
  EXPECT_EQ(planned_learning_trials(c), 80);  // 24 + 7 x 8
  // (80 - 24 + 12) trials x 0.25 s.
  EXPECT_DOUBLE_EQ(*eta_seconds(c), 17.0);
}

TEST(ProgressEstimate, ATrialBudgetIsThePlan) {
  ProgressCounts c = iterations_budget();
  c.iterations_budget.reset();
  c.trials_budget = 100;
  EXPECT_EQ(planned_learning_trials(c), 100);
  EXPECT_DOUBLE_EQ(*eta_seconds(c), 22.0);  // (76 + 12) x 0.25
}

TEST(ProgressEstimate, WithBothBudgetsTheSmallerPlanHolds) {
  ProgressCounts c = iterations_budget();
  c.iterations_budget = 5;
  c.trials_budget = 100;
  EXPECT_EQ(planned_learning_trials(c), 40);  // 24 + 2 x 8, under 100
  c.trials_budget = 30;
  EXPECT_EQ(planned_learning_trials(c), 30);
  EXPECT_DOUBLE_EQ(*eta_seconds(c), 4.5);  // (6 + 12) x 0.25
}

TEST(ProgressEstimate, BatchesOfVaryingSizeRoundTheMeanToATrial) {
  ProgressCounts c = iterations_budget();
  c.trials = 7;  // 7 / 3 a batch; 7 iterations to go: 16.33 more trials, 16 planned
  EXPECT_EQ(planned_learning_trials(c), 23);
}

TEST(ProgressEstimate, AResumedRunDividesByItsOwnTrialsAndTime) {
  ProgressCounts c = iterations_budget();
  c.session_trials = 8;  // resumed after iteration 2: one iteration in 4 s, 0.5 s a trial
  c.session_wall_seconds = 4;
  EXPECT_DOUBLE_EQ(*eta_seconds(c), 34.0);  // 68 x 0.5
}

TEST(ProgressEstimate, UnknownWithoutAPlanOrAMeasuredTrial) {
  ProgressCounts c = iterations_budget();
  c.iterations_budget.reset();
  EXPECT_FALSE(planned_learning_trials(c));
  EXPECT_FALSE(eta_seconds(c));
  EXPECT_EQ(eta_text(eta_seconds(c)), "ETA -");
  c = iterations_budget();
  c.session_trials = 0;
  c.session_wall_seconds = 0;
  EXPECT_FALSE(eta_seconds(c));
  c = iterations_budget();
  c.iterations = 0;  // no batch seen yet: its size is unknown
  c.trials = 0;
  EXPECT_FALSE(planned_learning_trials(c));
}

TEST(ProgressEstimate, OnlyTheFinalTrialsAreLeftAtTheEndOfTheBudget) {
  ProgressCounts c = iterations_budget();
  c.iterations = 10;
  c.trials = 80;
  c.session_trials = 80;
  c.session_wall_seconds = 20;
  EXPECT_EQ(planned_learning_trials(c), 80);
  EXPECT_DOUBLE_EQ(*eta_seconds(c), 3.0);  // 12 x 0.25
}

TEST(ProgressEstimate, DurationsReadAsPeopleSayThem) {
  EXPECT_EQ(duration_text(0), "0 s");
  EXPECT_EQ(duration_text(-3), "0 s");
  EXPECT_EQ(duration_text(59.4), "59 s");
  EXPECT_EQ(duration_text(59.6), "1 min 00 s");
  EXPECT_EQ(duration_text(185), "3 min 05 s");
  EXPECT_EQ(duration_text(3600), "1 h 00 min");
  EXPECT_EQ(duration_text(7620), "2 h 07 min");
  EXPECT_EQ(duration_text(10770), "3 h 00 min");  // 2 h 59 min 30 s
  EXPECT_EQ(eta_text(17.0), "ETA 17 s");
}

}  // namespace
}  // namespace laylearn
