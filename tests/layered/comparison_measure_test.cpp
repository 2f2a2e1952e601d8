#include "compare/comparison_measure.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "core/errors.hpp"
#include "core/policy_file.hpp"
#include "runs/learning_run.hpp"
#include "run_fixture.hpp"
#include "tasks/benchmark_tasks.hpp"

namespace laylearn {
namespace {

// CMA-ES on a noisy quadratic; every trial takes 3 s of robot time, so the sums are exact.
const char* kConfig = R"(layer: m
seed: 4
task: {name: noisy_quadratic, optimum: {x: 2, y: -1}, noise_sd: 1, seconds_per_trial: 3}
space:
  - {name: x, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: y, initial: 0, increment: 0.5, lower: -10, upper: 10}
learner: {name: cmaes, policies_per_iteration: 6}
trials_per_policy: 2
budget: {trials: 50}
final_trials: 7
)";

class ComparisonMeasure : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    std::ostringstream progress;
    LearnRequest request;
    request.config = write("c.yaml", kConfig);
    request.out = dir_ / "run";
    run_learning(request, progress);
  }
  const ParameterSpace space_{{{"x", "", 0, 0.5, -10, 10}, {"y", "", 0, 0.5, -10, 10}}};
};

TEST_F(ComparisonMeasure, TraceHoldsEachRecommendationAndTheTrialsSpentBeforeIt) {
  const RunTrace t = read_run_trace(dir_ / "run/iterations.jsonl", space_);
  // 50 trials allow 4 iterations of 6 policies x 2 trials.
  ASSERT_EQ(t.points.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(t.points[i].iteration, static_cast<std::int64_t>(i));
    EXPECT_EQ(t.points[i].trials, static_cast<std::int64_t>(12 * i));
    EXPECT_EQ(t.points[i].robot_seconds, 36.0 * static_cast<double>(i));
  }
  EXPECT_EQ(t.recommendations.front(), space_.initial());
  EXPECT_EQ(t.recommendations.back(),
            read_policy_file((dir_ / "run/result.yaml").string(), space_));
  EXPECT_NE(t.recommendations[1], t.recommendations[0]);  // CMA-ES's mean moves
}

TEST_F(ComparisonMeasure, CurveIsScoredOnTheFinalEvaluationsTrials) {
  const ParameterSpace& space = space_;
  NoisyQuadratic task(space, Eigen::Vector2d(2, -1), Eigen::Vector2d(1, 1), 1, {3, 0});
  ThreadEvaluator evaluator(task, 2);
  const Seed fresh = fresh_trials_seed(4, "m");
  const RunMeasure m =
      measure_run(RunDirectory{dir_ / "run"}, space, task, evaluator, {fresh, 0}, 7, 7);
  EXPECT_EQ(m.trials, 48);
  EXPECT_EQ(m.robot_seconds, 144.0);
  ASSERT_EQ(m.curve.size(), 5u);
  // The last recommendation on the same 7 trials is run_learning's final evaluation.
  EXPECT_EQ(m.curve.back().score, m.final_score);
  // The first is the initial policy on those trials.
  const EvalJob job{space.initial(), 7, fresh};
  const auto initial = evaluator.evaluate(std::span(&job, 1), {})[0];
  EXPECT_EQ(m.curve.front().score, initial.score);
  // Saved and read back bit for bit.
  const RunMeasure back = RunMeasure::from_json(nlohmann::json::parse(m.to_json().dump()));
  EXPECT_EQ(back.final_score, m.final_score);
  ASSERT_EQ(back.curve.size(), m.curve.size());
  for (std::size_t i = 0; i < m.curve.size(); ++i) EXPECT_EQ(back.curve[i].score, m.curve[i].score);
}

TEST_F(ComparisonMeasure, InBlocksEachBlockIsAFreshEvaluationAndTheFinalIsMeasuredOnThem) {
  const ParameterSpace& space = space_;
  NoisyQuadratic task(space, Eigen::Vector2d(2, -1), Eigen::Vector2d(1, 1), 1, {3, 0});
  ThreadEvaluator evaluator(task, 2);
  const Seed fresh = fresh_trials_seed(4, "m");
  const std::vector<EvalJob> jobs = fresh_jobs(space.initial(), 7, {fresh, 3});
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(jobs[0].trials, 3);
  EXPECT_EQ(jobs[1].trials, 3);
  EXPECT_EQ(jobs[2].trials, 1);
  EXPECT_EQ(jobs[1].seed, fresh.child("block").child(1));
  EXPECT_EQ(fresh_jobs(space.initial(), 7, {fresh, 0}).size(), 1u);
  // By hand: the mean of the trial values of the blocks, a policy's blocks seeded alike.
  const auto mean_of_blocks = [&](const Policy& p, int trials) {
    double sum = 0;
    for (const EvalJob& job : fresh_jobs(p, trials, {fresh, 3})) {
      const std::vector<EvalResult> r = evaluator.evaluate(std::span(&job, 1), {});
      for (const TrialOutcome& t : r[0].trials) sum += t.value;
    }
    return sum / trials;
  };
  const RunMeasure m =
      measure_run(RunDirectory{dir_ / "run"}, space, task, evaluator, {fresh, 3}, 4, 7);
  ASSERT_EQ(m.curve.size(), 5u);
  EXPECT_DOUBLE_EQ(m.curve.front().score, mean_of_blocks(space.initial(), 4));
  EXPECT_DOUBLE_EQ(fresh_score(task, evaluator, space.initial(), 4, {fresh, 3}),
                   m.curve.front().score);
  const Policy result = read_policy_file((dir_ / "run/result.yaml").string(), space);
  EXPECT_DOUBLE_EQ(m.final_score, mean_of_blocks(result, 7));
  // Not run_learning's final evaluation (one block of 7 on the unsplit seed).
  EXPECT_NE(m.final_score,
            ConfigNode::load_file((dir_ / "run/result.yaml").string()).at("score").as_double());
  EXPECT_EQ(m.trials, 48);
}

TEST_F(ComparisonMeasure, RefusesALogThatIsNotARunsIterations) {
  const auto bad = write("bad.jsonl", "{\"iteration\": 0}\n");
  try {
    read_run_trace(bad, space_);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_run_trace(dir_ / "missing.jsonl", space_), InputError);
}

}  // namespace
}  // namespace laylearn
