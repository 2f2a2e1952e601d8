// `laylearn evaluate`: any layer's policy on fresh trials, summed up as its task declares
// (Task::summarise): the summary against the trials it came from, the same trials for any number
// of robots, a learned result measured, ball acquisition's summary (on another gait) equal to
// `acquisition evaluate`'s, and bad input refused with status 2 before any trial runs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../layered/run_fixture.hpp"
#include "core/stats.hpp"
#include "run_program.hpp"
#include "small_quadratic.hpp"
#include "tiny_reproduction.hpp"

namespace laylearn {
namespace {

using testing::configs;
using testing::Finished;
using testing::run_program;

const std::string kQuadratic = testing::small_quadratic(5, "{trials: 24}", 2);

class EvaluateCommand : public testing::TempDirTest {
 protected:
  Finished program(const std::vector<std::string>& args, const std::string& name) {
    return run_program(args, (dir_ / ("log-" + name)).string());
  }
  nlohmann::json evaluate(const std::vector<std::string>& args, const std::string& name) {
    std::vector<std::string> a{"evaluate"};
    a.insert(a.end(), args.begin(), args.end());
    a.push_back("--json");
    const Finished f = program(a, name);
    EXPECT_EQ(f.status, 0) << f.err;
    return nlohmann::json::parse(f.out);
  }
};

TEST_F(EvaluateCommand, TheDefaultSummaryIsTheTrialsMeanAndTInterval) {
  const std::string config = write("q.yaml", kQuadratic).string();
  const auto trials_out = dir_ / "trials.jsonl";
  const auto j = evaluate(
      {config, "--trials", "9", "--seed", "3", "--trials-out", trials_out.string()}, "summary");
  EXPECT_EQ(j["layer"], "q");
  EXPECT_EQ(j["task"], "noisy_quadratic");
  EXPECT_EQ(j["policy"], nlohmann::json({{"x", 0.0}, {"y", 0.0}}));
  // 9 trials as evaluations of the layer's trials_per_policy (2): 4 of 2 and one of 1.
  EXPECT_EQ(j["evaluations"], nlohmann::json({{"count", 5}, {"trials_per_evaluation", 2}}));
  std::vector<double> values;
  std::istringstream lines(read(trials_out));
  for (std::string line; std::getline(lines, line);)
    values.push_back(nlohmann::json::parse(line)["value"].get<double>());
  ASSERT_EQ(values.size(), 9u);
  const MeanT95 m = mean_t95(values);
  EXPECT_EQ(j["trials"], 9);
  EXPECT_EQ(j["score"].get<double>(), m.mean);  // the quadratic's score is the mean
  EXPECT_EQ(j["mean_value"].get<double>(), m.mean);
  EXPECT_EQ(j["ci95"]["method"], "t");
  EXPECT_EQ(j["ci95"]["lo"].get<double>(), m.ci95->first);
  EXPECT_EQ(j["ci95"]["hi"].get<double>(), m.ci95->second);
  EXPECT_DOUBLE_EQ(j["robot_seconds"].get<double>(), 9 * 0.25);
  // Near the initial policy's true score, -(3^2 + 2^2) = -13, with noise of sd 1.
  EXPECT_NEAR(j["score"].get<double>(), -13, 2);
}

TEST_F(EvaluateCommand, TheSameTrialsForAnyNumberOfRobots) {
  const std::string config = write("q.yaml", kQuadratic).string();
  const Finished one = program({"evaluate", config, "--trials", "7", "--robots", "1"}, "one");
  const Finished two = program({"evaluate", config, "--trials", "7", "--robots", "2"}, "two");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(two.out, one.out);
  EXPECT_NE(one.out.find("q (noisy_quadratic), the initial policy: score "), std::string::npos)
      << one.out;
  EXPECT_NE(one.err.find("evaluation 4/4: 7/7 trials"), std::string::npos) << one.err;
}

TEST_F(EvaluateCommand, ALearnedResultIsMeasuredThroughPolicy) {
  const std::string config = write("q.yaml", kQuadratic).string();
  const auto run = dir_ / "run";
  ASSERT_EQ(program({"learn", config, "--out", run.string()}, "learn").status, 0);
  const auto j =
      evaluate({config, "--policy", (run / "result.yaml").string(), "--trials", "4"}, "learned");
  const auto initial = evaluate({config, "--trials", "4"}, "initial");
  EXPECT_NE(j["policy"], initial["policy"]);  // it learned
  EXPECT_GT(j["score"].get<double>(), initial["score"].get<double>());
}

TEST_F(EvaluateCommand, BallAcquisitionSumsUpAsAcquisitionEvaluate) {
  const auto j =
      evaluate({configs("acquisition.yaml"), "--trials", "3", "--seed", "3", "--robots", "1"},
               "acquisition");
  const Finished a = program({"acquisition", "evaluate", "--gait", configs("gait-learned.yaml"),
                              "--trials", "3", "--seed", "3", "--json"},
                             "acquisition-evaluate");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(j["ball_acquisition"], nlohmann::json::parse(a.out));
  EXPECT_EQ(j["score"], j["ball_acquisition"]["success_rate"]);
  EXPECT_EQ(j["ci95"]["method"], "wilson");
}

TEST_F(EvaluateCommand, GaitTraversalListsItsSpeeds) {
  const auto j = evaluate({configs("gait.yaml"), "--trials", "2", "--robots", "1"}, "gait");
  const auto& speeds = j["gait_traversal"]["speeds_mm_s"];
  ASSERT_EQ(speeds.size(), 2u);
  EXPECT_DOUBLE_EQ(j["score"].get<double>(),
                   (speeds[0].get<double>() + speeds[1].get<double>()) / 2);
  EXPECT_TRUE(j["gait_traversal"].contains("falls"));
}

TEST_F(EvaluateCommand, BadInputIsRefusedWithStatusTwoBeforeAnyTrial) {
  const std::string config = write("q.yaml", kQuadratic).string();
  write("partial.yaml", "x: 1\n");
  const auto refused = [&](const std::vector<std::string>& args, const std::string& says) {
    std::vector<std::string> a{"evaluate"};
    a.insert(a.end(), args.begin(), args.end());
    const Finished f = program(a, "refused");
    EXPECT_EQ(f.status, 2) << f.err;
    EXPECT_NE(f.err.find(says), std::string::npos) << f.err;
    EXPECT_TRUE(f.out.empty()) << f.out;
    EXPECT_EQ(f.err.find("evaluation 1/"), std::string::npos) << f.err;
  };
  refused({(dir_ / "missing.yaml").string(), "--trials", "2"}, "which does not exist");
  refused({dir_.string(), "--trials", "2"}, "a learn config file");
  refused({config, "--gait", configs("gait-initial.yaml"), "--trials", "2"},
          "a task with a gait setting for --gait");
  refused({configs("acquisition.yaml"), "--gait", (dir_ / "nogait.yaml").string(), "--trials", "2"},
          "an existing gait file");
  refused({config, "--policy", (dir_ / "partial.yaml").string(), "--trials", "2"}, "partial.yaml");
  refused({config, "--trials", "0"}, "--trials");
  refused({config, "--trials", "2", "--trials-out", (dir_ / "no" / "t.jsonl").string()},
          "whose folder does not exist");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "no"));
}

}  // namespace
}  // namespace laylearn
