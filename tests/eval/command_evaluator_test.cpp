#include "eval/command_evaluator.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "robot/gait_file.hpp"
#include "tasks/ball_acquisition.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

const ParameterSpace kSpace{{{"x", "", 0, 1, -5, 5}, {"y", "", 0, 1, -5, 5}}};
const ConfigNode kTaskNode =
    ConfigNode::parse("{name: noisy_quadratic, optimum: {x: 3, y: -2}, noise_sd: 1}", "t");
const std::string kServe = std::string("'") + LAYLEARN_BINARY + "' robot serve";

// A gait file's policy written inline, as flow YAML: {parameter: value, ...}.
std::string inline_gait_text(const std::string& gait_file) {
  const ConfigNode policy = ConfigNode::load_file(configs_dir() + "/" + gait_file).at("policy");
  std::string out;
  for (const std::string& key : policy.keys()) {
    out += (out.empty() ? "{" : ", ") + key + ": " + policy.at(key).yaml().Scalar();
  }
  return out + "}";
}

std::vector<EvalJob> jobs(int n) {
  std::vector<EvalJob> out;
  for (int j = 0; j < n; ++j) out.push_back({Eigen::Vector2d(j * 0.5, -j * 0.25), 3, Seed(7 + j)});
  return out;
}

TEST(CommandEvaluator, RobotProcessesGiveWhatThreadsGiveAndLogEachEvaluationWhole) {
  const auto task = make_task(kTaskNode, kSpace, "/tmp");
  const auto batch = jobs(7);
  ThreadEvaluator threads(*task, 1);
  const auto expected = threads.evaluate(batch, {});
  CommandEvaluator robots(*task, make_remote_task(kTaskNode, kSpace, "/tmp"), 2,
                          {kServe, 30, 30, 3}, nullptr);
  EXPECT_EQ(robots.robots(), 2);
  for (int round = 0; round < 2; ++round) {  // the robots serve batch after batch
    std::vector<std::pair<std::size_t, int>> seen;
    const auto got = robots.evaluate(batch, [&](std::size_t j, int k, const TrialOutcome& o) {
      EXPECT_EQ(o, expected[j].trials[static_cast<std::size_t>(k)]);
      seen.emplace_back(j, k);
    });
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t j = 0; j < got.size(); ++j) {
      EXPECT_EQ(got[j].trials, expected[j].trials);
      EXPECT_EQ(got[j].score, expected[j].score);
      EXPECT_EQ(got[j].robot_seconds, expected[j].robot_seconds);
    }
    // Each evaluation's trials arrive together, in order, once it is complete.
    ASSERT_EQ(seen.size(), 21u);
    for (std::size_t i = 0; i < seen.size(); i += 3) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(seen[i + static_cast<std::size_t>(k)], std::make_pair(seen[i].first, k));
      }
    }
  }
}

// A robot on another machine sees none of the host's files: with the gait written inline and
// `perception` left out (its defaults are configs/perception.yaml's) the acquisition task needs
// none, so a robot told of a folder that does not exist serves it, and its trial is the one the
// shipped config's settings (gait and perception files) give on the threads backend.
TEST(CommandEvaluator, ARobotServesTheAcquisitionTaskWithAnInlineGaitAndNoHostFiles) {
  const ParameterSpace& space = acquisition_space();
  const ConfigNode with_files = ConfigNode::parse(
      "{name: ball_acquisition, gait: gait-learned.yaml, perception: perception.yaml}", "t");
  const ConfigNode path_free = ConfigNode::parse(
      "{name: ball_acquisition, gait: " + inline_gait_text("gait-learned.yaml") + "}", "t");
  const std::vector<EvalJob> job{{space.initial(), 1, Seed(5).child("evaluate").child(0)}};
  const auto host_task = make_task(with_files, space, configs_dir());
  ThreadEvaluator threads(*host_task, 1);
  const auto expected = threads.evaluate(job, {});
  const auto task = make_task(path_free, space, configs_dir());
  CommandEvaluator robot(*task, make_remote_task(path_free, space, "/no/such/host/folder"), 1,
                         {kServe, 60, 60, 1}, nullptr);
  const auto got = robot.evaluate(job, {});
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].trials, expected[0].trials);
}

TEST(CommandEvaluator, ThePythonSkeletonTakesTheShippedRobotTasksAsLaylearnSendsThem) {
  const std::string driver = std::string("python3 '") + LAYLEARN_SOURCE_DIR +
                             "/scripts/physical_robot_driver.py' --physical";
  const auto failure = [&](const ConfigNode& node, const ParameterSpace& space) -> std::string {
    const auto task = make_task(node, space, configs_dir());
    CommandEvaluator robot(*task, make_remote_task(node, space, configs_dir()), 1,
                           {driver, 30, 30, 1}, nullptr);
    try {
      const std::vector<EvalJob> job{{space.initial(), 1, Seed(1)}};
      robot.evaluate(job, {});
    } catch (const RobotFailure& e) {
      return e.what();
    }
    return "";
  };
  const ConfigNode gait_task = ConfigNode::load_file(configs_dir() + "/gait.yaml").at("task");
  EXPECT_NE(failure(gait_task, gait_space()).find("NotImplementedError: walk_traversal"),
            std::string::npos);
  const ConfigNode acquisition_task =
      ConfigNode::load_file(configs_dir() + "/acquisition.yaml").at("task");
  EXPECT_NE(failure(acquisition_task, acquisition_space()).find("the frozen gait inline"),
            std::string::npos);
  const ConfigNode inline_gait =
      ConfigNode::parse("{name: ball_acquisition, gait: " + inline_gait_text("gait-learned.yaml") +
                            ", perception: perception.yaml}",
                        "t");
  EXPECT_NE(
      failure(inline_gait, acquisition_space()).find("NotImplementedError: acquisition_trial"),
      std::string::npos);
}

TEST(CommandEvaluator, ARobotAnsweringTheWrongRequestIsRetriedThenReported) {
  const auto task = make_task(kTaskNode, kSpace, "/tmp");
  const std::string liar =
      R"(echo '{"type":"hello","protocol":1,"robot":"liar","tasks":["noisy_quadratic"]}'; )"
      R"(read line; echo '{"type":"done","id":999999999}'; cat)";
  std::ostringstream notes;
  CommandEvaluator robots(*task, make_remote_task(kTaskNode, kSpace, "/tmp"), 1, {liar, 5, 5, 2},
                          &notes);
  bool called = false;
  try {
    robots.evaluate(jobs(1), [&](std::size_t, int, const TrialOutcome&) { called = true; });
    FAIL() << "no RobotFailure";
  } catch (const RobotFailure& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("robot 1 ('liar') (command: echo "), std::string::npos) << m;
    EXPECT_NE(m.find("failed one evaluation 2 times; try 1: answered request 999999999 during "
                     "request "),
              std::string::npos)
        << m;
  }
  EXPECT_FALSE(called);
  EXPECT_NE(notes.str().find("laylearn: robot 1 ('liar') answered request 999999999"),
            std::string::npos)
      << notes.str();
}

TEST(CommandEvaluator, ARobotThatNeverSaysHelloFailsTheConstructor) {
  const auto task = make_task(kTaskNode, kSpace, "/tmp");
  try {
    CommandEvaluator robots(*task, make_remote_task(kTaskNode, kSpace, "/tmp"), 1,
                            {"echo starting up; exit 4", 5, 5, 2}, nullptr);
    FAIL() << "no RobotFailure";
  } catch (const RobotFailure& e) {
    EXPECT_STREQ(e.what(),
                 "robot 1 could not be started (command: echo starting up; exit 4): sent a "
                 "malformed hello (not JSON): 'starting up' (2 tries)");
  }
  try {
    CommandEvaluator robots(*task, make_remote_task(kTaskNode, kSpace, "/tmp"), 1,
                            {"exit 4", 5, 5, 1}, nullptr);
    FAIL() << "no RobotFailure";
  } catch (const RobotFailure& e) {
    EXPECT_STREQ(e.what(),
                 "robot 1 could not be started (command: exit 4): exited before its hello (exit "
                 "status 4) (1 tries)");
  }
}

}  // namespace
}  // namespace laylearn
