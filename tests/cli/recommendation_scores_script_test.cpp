// scripts/recommendation_scores.py on a hand-made comparison directory, scoring with the real
// program.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "../layered/run_fixture.hpp"
#include "run_program.hpp"
#include "run_script.hpp"

namespace laylearn {
namespace {

using testing::ScriptRun;

ScriptRun run_script(const std::string& args) {
  return testing::run_script("recommendation_scores.py", args + " --laylearn " LAYLEARN_BINARY);
}

// An acquisition policy with slowdown_dist `d` (the other parameters the paper's initial ones).
nlohmann::json policy(double d) {
  return {{"slowdown_dist", d},
          {"slowdown_factor", 0.8},
          {"capture_angle", 15.0},
          {"capture_dist", 110.0},
          {"turn_cutoff", 90.0}};
}

// An iteration record as the learners log it: `policies` policies of `trials` trials each.
std::string iteration(int i, double base, double next, int policies, int trials) {
  nlohmann::json ps = nlohmann::json::array();
  for (int k = 0; k < policies; ++k) {
    nlohmann::json ts = nlohmann::json::array();
    for (int t = 0; t < trials; ++t) ts.push_back({{"value", 0.0}, {"robot_seconds", 1.0}});
    ps.push_back({{"values", policy(base)}, {"score", 0.0}, {"trials", ts}});
  }
  return nlohmann::json{{"iteration", i},
                        {"base", policy(base)},
                        {"next_base", policy(next)},
                        {"policies", ps}}
             .dump() +
         "\n";
}

class RecommendationScoresScript : public testing::TempDirTest {
 protected:
  // runs/LEARNER/seed-1 with three iterations of 2 policies x 2 trials: the recommendations are
  // slowdown_dist d0 (0 trials), d1 (4), d2 (8), d3 (12).
  // The task is configs/acquisition.yaml's, its paths relative to configs/ (comparison.json's
  // `config` names the config the comparison was started with).
  void add_run(const std::string& learner, double d0, double d1, double d2, double d3,
               const std::string& task =
                   "{name: ball_acquisition, gait: gait-learned.yaml, "
                   "mode: continuous, perception: perception.yaml}") const {
    const auto run = dir_ / "cmp" / "runs" / learner / "seed-1";
    std::filesystem::create_directories(run);
    write("cmp/comparison.json",
          nlohmann::json{{"config", std::string(LAYLEARN_SOURCE_DIR) + "/configs/acquisition.yaml"}}
              .dump());
    write("cmp/runs/" + learner + "/seed-1/config.yaml", "task: " + task + "\n");
    write("cmp/runs/" + learner + "/seed-1/iterations.jsonl",
          iteration(0, d0, d1, 2, 2) + iteration(1, d1, d2, 2, 2) + iteration(2, d2, d3, 2, 2));
    write("cmp/runs/" + learner + "/seed-1/result.yaml", "policy: {}\n");
  }
  // The slowdown_dist of every policy the script scored, from the policy files it wrote.
  std::vector<double> scored_slowdown_dists() const {
    std::vector<double> out;
    for (const auto& e : std::filesystem::directory_iterator(dir_ / "out" / "evaluations")) {
      if (e.path().extension() != ".json") continue;
      out.push_back(nlohmann::json::parse(read(e.path()))["policy"]["slowdown_dist"]);
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  std::string args(const std::string& at) const {
    return (dir_ / "cmp").string() + " --learners bayes_opt --at " + at +
           " --trials 1 --robots 1 --out " + (dir_ / "out").string();
  }
};

TEST_F(RecommendationScoresScript, ScoresTheRecommendationMadeWithinEachBudgetOnTheSameTrials) {
  add_run("policy_gradient", 200, 210, 220, 230);
  add_run("bayes_opt", 200, 500, 600, 700);
  // 5 trials: bayes_opt's recommendation after its first iteration (4 trials); 8: after two.
  // The reference is scored at its budgets and at its end (12 trials).
  const ScriptRun r = run_script(args("5,8"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(scored_slowdown_dists(), (std::vector<double>{210, 220, 230, 500, 600}));
  EXPECT_NE(r.out.find("| bayes_opt | 5 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| policy_gradient | 12 |"), std::string::npos) << r.out;
  // Each score is the program's own for that policy on seed 5000 + 1, and the table says so.
  const auto scores = nlohmann::json::parse(read(dir_ / "out" / "scores.json"));
  EXPECT_EQ(scores["seed_base"], 5000);
  EXPECT_EQ(scores["reference_final_trials"], 12);
  const auto policy_file = write("p.yaml", "policy: " + policy(600).dump() + "\n");
  const auto direct =
      testing::run_program({"acquisition", "evaluate", "--policy", policy_file.string(), "--gait",
                            std::string(LAYLEARN_SOURCE_DIR) + "/configs/gait-learned.yaml",
                            "--trials", "1", "--seed", "5001", "--json"},
                           (dir_ / "direct").string());
  ASSERT_EQ(direct.status, 0) << direct.err;
  const double rate = nlohmann::json::parse(direct.out)["success_rate"];
  EXPECT_EQ(scores["learners"]["bayes_opt"]["8"]["per_seed"][0].get<double>(), rate);
  const double ref = scores["learners"]["policy_gradient"]["12"]["per_seed"][0];
  EXPECT_EQ(scores["learners"]["bayes_opt"]["8"]["minus_reference_final"]["mean"].get<double>(),
            rate - ref);
}

TEST_F(RecommendationScoresScript, ScoresOnTheComparisonsCaptureSettingsAndReward) {
  // A comparison whose task has its own capture rule (a tilt threshold no stall reaches) and the
  // under-chin reward: each score is the program's for that policy with the same --capture and
  // --reward, not the default task's (which captures one of these three trials).
  const std::string task =
      "{name: ball_acquisition, gait: gait-initial.yaml, mode: continuous, "
      "perception: perception.yaml, reward: under_chin, capture: {captured_above_tilt_deg: -20}}";
  add_run("policy_gradient", 200, 210, 220, 230, task);
  add_run("bayes_opt", 200, 500, 600, 700, task);
  const ScriptRun r = run_script((dir_ / "cmp").string() +
                                 " --learners bayes_opt --at 8 --trials 3 --robots 1 --out " +
                                 (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto scores = nlohmann::json::parse(read(dir_ / "out" / "scores.json"));
  EXPECT_EQ(scores["reward"], "under_chin");
  const auto policy_file = write("p.yaml", "policy: " + policy(600).dump() + "\n");
  const auto capture_file = write("c.yaml", "captured_above_tilt_deg: -20\n");
  const auto rate = [&](std::vector<std::string> extra, const char* log) {
    std::vector<std::string> a = {
        "acquisition", "evaluate",
        "--policy",    policy_file.string(),
        "--gait",      std::string(LAYLEARN_SOURCE_DIR) + "/configs/gait-initial.yaml",
        "--trials",    "3",
        "--seed",      "5001",
        "--json"};
    a.insert(a.end(), extra.begin(), extra.end());
    const auto run = testing::run_program(a, (dir_ / log).string());
    EXPECT_EQ(run.status, 0) << run.err;
    return nlohmann::json::parse(run.out)["success_rate"].get<double>();
  };
  const double as_the_task =
      rate({"--capture", capture_file.string(), "--reward", "under_chin"}, "task");
  EXPECT_GT(rate({}, "default"), as_the_task) << "the test needs a difference to see";
  EXPECT_EQ(scores["learners"]["bayes_opt"]["8"]["per_seed"][0].get<double>(), as_the_task);
}

TEST_F(RecommendationScoresScript, AnInterruptedRunKeepsTheEvaluationsItFinished) {
  add_run("policy_gradient", 200, 210, 220, 230);
  add_run("bayes_opt", 200, 500, 600, 700);
  ASSERT_EQ(run_script(args("4")).status, 0);
  // A kept evaluation is read, not run again: mark one and see the mark in the table.
  for (const auto& e : std::filesystem::directory_iterator(dir_ / "out" / "evaluations")) {
    if (e.path().extension() != ".json") continue;
    auto j = nlohmann::json::parse(read(e.path()));
    if (j["policy"]["slowdown_dist"] != 500) continue;
    j["success_rate"] = 0.625;
    write(std::filesystem::relative(e.path(), dir_).string(), j.dump());
  }
  const ScriptRun again = run_script(args("4"));
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("| bayes_opt | 4 | 0.625 |"), std::string::npos) << again.out;
}

TEST_F(RecommendationScoresScript, BadInputExitsWithStatusTwo) {
  EXPECT_EQ(run_script(args("4")).status, 2);  // no runs
  add_run("policy_gradient", 200, 210, 220, 230);
  add_run("bayes_opt", 200, 500, 600, 700);
  EXPECT_EQ(run_script(args("four")).status, 2);
  // A task `acquisition evaluate` cannot run as the comparison did.
  add_run("policy_gradient", 200, 210, 220, 230,
          "{name: ball_acquisition, gait: gait-learned.yaml, time_limit_s: 30, "
          "perception: perception.yaml}");
  EXPECT_EQ(run_script(args("4")).status, 2);
  add_run("policy_gradient", 200, 210, 220, 230, "{name: bernoulli}");
  EXPECT_EQ(run_script(args("4")).status, 2);
  add_run("policy_gradient", 200, 210, 220, 230);
  write("cmp/runs/bayes_opt/seed-1/iterations.jsonl", "{not json\n");
  EXPECT_EQ(run_script(args("4")).status, 2);
  // Refused before any trial ran: the reference learner's good runs were not scored either.
  EXPECT_TRUE(scored_slowdown_dists().empty());
}

}  // namespace
}  // namespace laylearn
