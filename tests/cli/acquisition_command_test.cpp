// laylearn acquisition evaluate and learn --gait, run as a user would.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "../layered/run_fixture.hpp"
#include "run_program.hpp"

namespace laylearn {
namespace {

using testing::run_program;

class AcquisitionCommand : public testing::TempDirTest {
 protected:
  std::string gait() const {
    return std::string(LAYLEARN_SOURCE_DIR) + "/configs/gait-initial.yaml";
  }
  std::string log(const char* name) const { return (dir_ / name).string(); }
};

TEST_F(AcquisitionCommand, TheResultIsTheSameWithOneAndTwoRobots) {
  // 14 trials: an evaluation of 12 and one of 2.
  const auto one =
      run_program({"acquisition", "evaluate", "--gait", gait(), "--trials", "14", "--seed", "3",
                   "--robots", "1", "--json", "--trace", (dir_ / "t1.jsonl").string(),
                   "--trials-out", (dir_ / "o1.jsonl").string()},
                  log("one"));
  const auto two =
      run_program({"acquisition", "evaluate", "--gait", gait(), "--trials", "14", "--seed", "3",
                   "--robots", "2", "--json", "--trace", (dir_ / "t2.jsonl").string()},
                  log("two"));
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(read(dir_ / "t1.jsonl"), read(dir_ / "t2.jsonl"));
  const auto j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j["trials"], 14);
  const int k = j["successes"];
  // The per-trial checks of a capture below need one (9 of these 14 on the present model).
  EXPECT_GT(k, 0);
  EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), k / 14.0);
  EXPECT_LE(j["ci95"][0].get<double>(), k / 14.0);
  EXPECT_GE(j["ci95"][1].get<double>(), k / 14.0);
  EXPECT_EQ(j["near_wall"]["trials"].get<int>() + j["open_field"]["trials"].get<int>(), 14);
  EXPECT_EQ(j["near_wall"]["successes"].get<int>() + j["open_field"]["successes"].get<int>(), k);
  EXPECT_GT(j["robot_seconds"].get<double>(), 14.0);
  // Progress on stderr: a line per finished evaluation, the last one with every trial and the
  // summary's captures.
  for (const auto* r : {&one, &two}) {
    EXPECT_NE(r->err.find("evaluation 1/2: "), std::string::npos) << r->err;
    EXPECT_NE(r->err.find("evaluation 2/2: 14/14 trials, " + std::to_string(k) + " captures"),
              std::string::npos)
        << r->err;
  }
  // The trace: one line per camera frame, every line with the agreed fields, trials numbered
  // 0..13 across the two evaluations, and one success event per success.
  const std::string trace = read(dir_ / "t1.jsonl");
  std::istringstream in(trace);
  int lines = 0, successes = 0, last_trial = -1;
  for (std::string line; std::getline(in, line); ++lines) {
    const auto x = nlohmann::json::parse(line);
    EXPECT_GE(x["trial"].get<int>(), last_trial);
    last_trial = x["trial"];
    for (const char* key : {"t", "trial", "robot", "ball", "head", "percept", "state", "events"})
      ASSERT_TRUE(x.contains(key)) << key << " in " << line;
    for (const auto& e : x["events"]) successes += e == "success";
  }
  EXPECT_GT(lines, 14 * 30);
  EXPECT_EQ(successes, k);
  EXPECT_EQ(last_trial, 13);
  // --trials-out: one line per trial, in order, agreeing with the summary.
  std::istringstream per_trial(read(dir_ / "o1.jsonl"));
  int rows = 0, ok = 0, near = 0, under_chin = 0;
  for (std::string line; std::getline(per_trial, line); ++rows) {
    const auto x = nlohmann::json::parse(line);
    EXPECT_EQ(x["evaluation"], rows < 12 ? 0 : 1);
    EXPECT_EQ(x["trial"], rows < 12 ? rows : rows - 12);
    ok += x["success"].get<bool>();
    near += x["near_wall"].get<bool>();
    EXPECT_GT(x["robot_seconds"].get<double>(), 0);
    if (x["attempted"].get<bool>()) {
      EXPECT_TRUE(x.contains("attempt_true_distance_mm"));
      EXPECT_TRUE(x.contains("sensed_tilt_deg"));
    }
    if (x["success"].get<bool>()) {
      // A capture is sensed with the ball in the lowered head's reach (the neck base to the
      // chin is well under 200 mm), in front of the neck base.
      ASSERT_TRUE(x.contains("sensed_true_distance_mm")) << line;
      EXPECT_GT(x["sensed_true_distance_mm"].get<double>(), 0.0) << line;
      EXPECT_LT(x["sensed_true_distance_mm"].get<double>(), 200.0) << line;
      EXPECT_LT(std::abs(x["sensed_true_angle_deg"].get<double>()), 90.0) << line;
      EXPECT_EQ(x["captured_under_chin"].get<bool>(),
                x["sensed_true_distance_mm"].get<double>() <= 100.0)
          << line;
      under_chin += x["captured_under_chin"].get<bool>();
    } else {
      EXPECT_FALSE(x["captured_under_chin"].get<bool>()) << line;
    }
    if (x.contains("sensed_true_distance_mm")) {
      // What the ball touched when the tilt was read: named parts of the robot, each once.
      ASSERT_TRUE(x["sensed_ball_touches"].is_array()) << line;
      std::set<std::string> parts;
      for (const auto& part : x["sensed_ball_touches"]) {
        const std::string name = part.get<std::string>();
        EXPECT_TRUE(name == "chest" || name == "chin" || name == "head" || name == "leg") << line;
        EXPECT_TRUE(parts.insert(name).second) << line;
      }
    }
  }
  EXPECT_EQ(rows, 14);
  EXPECT_EQ(ok, k);
  EXPECT_EQ(near, j["near_wall"]["trials"].get<int>());
  EXPECT_EQ(under_chin, j["captures_under_chin"].get<int>());
}

TEST_F(AcquisitionCommand, BadInputExitsWithStatusTwo) {
  const auto no_gait = run_program({"acquisition", "evaluate", "--gait",
                                    (dir_ / "none.yaml").string(), "--trials", "1", "--json"},
                                   log("a"));
  EXPECT_EQ(no_gait.status, 2);
  EXPECT_NE(no_gait.err.find("none.yaml"), std::string::npos) << no_gait.err;
  const auto unknown =
      write("p1.yaml",
            "policy: {slowdown_dist: 200, slowdown_factor: 0.8, capture_angle: 15, "
            "capture_dist: 110, turn_cutoff: 90, speed: 3}\n");
  const auto missing =
      write("p2.yaml",
            "policy: {slowdown_dist: 200, slowdown_factor: 0.8, capture_angle: 15, "
            "capture_dist: 110}\n");
  const auto outside =
      write("p3.yaml",
            "policy: {slowdown_dist: 200, slowdown_factor: 1.5, capture_angle: 15, "
            "capture_dist: 110, turn_cutoff: 90}\n");
  // --trials-out into a folder that does not exist is refused before any trial runs.
  const auto to_nowhere =
      run_program({"acquisition", "evaluate", "--gait", gait(), "--trials", "24",
                   "--trials-out", (dir_ / "no/such/folder/t.jsonl").string()},
                  log("c"));
  EXPECT_EQ(to_nowhere.status, 2) << to_nowhere.err;
  EXPECT_NE(to_nowhere.err.find("key '--trials-out': expected a file in an existing folder, found '" +
                                (dir_ / "no/such/folder/t.jsonl").string() +
                                "', whose folder does not exist"),
            std::string::npos)
      << to_nowhere.err;
  for (const auto& p : {unknown, missing, outside}) {
    const auto r = run_program({"acquisition", "evaluate", "--policy", p.string(), "--gait", gait(),
                                "--trials", "1", "--json"},
                               log("b"));
    EXPECT_EQ(r.status, 2) << p;
    EXPECT_NE(r.err.find(p.filename().string()), std::string::npos) << r.err;
  }
}

TEST_F(AcquisitionCommand, LearnGaitIsRefusedForATaskWithoutAGait) {
  const auto cfg = write("q.yaml", R"(task: {name: noisy_quadratic, optimum: {x: 1}}
space: [{name: x, initial: 0, increment: 1, lower: -5, upper: 5}]
learner: {name: policy_gradient}
trials_per_policy: 1
budget: {iterations: 1}
)");
  const auto r = run_program(
      {"learn", cfg.string(), "--out", (dir_ / "run").string(), "--gait", gait()}, log("c"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("gait"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "run"));
}

TEST_F(AcquisitionCommand, LearnGaitMustNameAnExistingFile) {
  const auto r =
      run_program({"learn", std::string(LAYLEARN_SOURCE_DIR) + "/configs/acquisition.yaml", "--out",
                   (dir_ / "run").string(), "--gait", (dir_ / "missing-gait.yaml").string()},
                  log("d"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing-gait.yaml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace laylearn
