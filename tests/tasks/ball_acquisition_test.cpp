// The ball-acquisition task: its settings are checked, it is registered, and an evaluation is a
// pure function of (policy, trials, seed) on a fresh or a reused robot.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/policy_file.hpp"
#include "robot/gait_file.hpp"
#include "tasks/ball_acquisition.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

const std::filesystem::path kConfigs = configs_dir();

ConfigNode task_node(const std::string& yaml) { return ConfigNode::parse(yaml, "test.yaml"); }

const BallAcquisition& task() {
  static const auto t = make_task(task_node("{name: ball_acquisition, gait: gait-initial.yaml}"),
                                  acquisition_space(), kConfigs);
  return dynamic_cast<const BallAcquisition&>(*t);
}

TEST(BallAcquisitionSettings, ReadFromTheTaskNode) {
  const BallAcquisitionSettings s = read_ball_acquisition_settings(
      task_node("{name: ball_acquisition, gait: gait-initial.yaml, mode: reset, time_limit_s: 30, "
                "near_wall_mm: 150, perception: perception.yaml, reward: under_chin}"),
      kConfigs);
  EXPECT_EQ(s.mode, AcquisitionMode::reset);
  EXPECT_EQ(s.reward, AcquisitionReward::under_chin);
  EXPECT_EQ(s.time_limit_s, 30);
  EXPECT_EQ(s.near_wall_mm, 150);
  EXPECT_EQ(s.gait.locus_time, read_gait_file(initial_gait_path()).locus_time);
  EXPECT_EQ(s.perception.ball.persist_frames, 4);
}

TEST(BallAcquisitionSettings, BadSettingsAreRefused) {
  for (const char* bad :
       {"{name: ball_acquisition}",                           // no gait
        "{name: ball_acquisition, gait: no-such-gait.yaml}",  // missing file
        "{name: ball_acquisition, gait: gait-initial.yaml, mode: sometimes}",
        "{name: ball_acquisition, gait: gait-initial.yaml, reward: tilt}",
        "{name: ball_acquisition, gait: gait-initial.yaml, time_limit_s: 0}",
        "{name: ball_acquisition, gait: gait-initial.yaml, near_wall: 200}",
        "{name: ball_acquisition, gait: gait-initial.yaml, perception: nope.yaml}"}) {
    EXPECT_THROW(read_ball_acquisition_settings(task_node(bad), kConfigs), InputError) << bad;
  }
}

// The gait written inline, {parameter: value}, the path-free form a robot on another machine can
// serve: the gait-learned.yaml file's policy map as flow YAML.
std::string inline_learned_gait() {
  const ConfigNode policy =
      ConfigNode::load_file((kConfigs / "gait-learned.yaml").string()).at("policy");
  std::string out;
  for (const std::string& key : policy.keys()) {
    out += (out.empty() ? "{" : ", ") + key + ": " + policy.at(key).yaml().Scalar();
  }
  return out + "}";
}

TEST(BallAcquisitionSettings, TheGaitMayBeWrittenInline) {
  const BallAcquisitionSettings from_file = read_ball_acquisition_settings(
      task_node("{name: ball_acquisition, gait: gait-learned.yaml}"), kConfigs);
  const BallAcquisitionSettings in_line = read_ball_acquisition_settings(
      task_node("{name: ball_acquisition, gait: " + inline_learned_gait() + "}"), kConfigs);
  EXPECT_EQ(in_line.gait.locus_time, from_file.gait.locus_time);
  EXPECT_NE(in_line.gait.locus_time, read_gait_file(initial_gait_path()).locus_time);
  // It walks the same: one trial on either task is the same trial.
  const ParameterSpace& space = acquisition_space();
  const auto file_task =
      make_task(task_node("{name: ball_acquisition, gait: gait-learned.yaml}"), space, kConfigs);
  const auto inline_task = make_task(
      task_node("{name: ball_acquisition, gait: " + inline_learned_gait() + "}"), space, kConfigs);
  const Seed seed = Seed(3).child("evaluate").child(0);
  EXPECT_EQ(file_task->make_worker()->evaluate(space.initial(), 1, seed, nullptr),
            inline_task->make_worker()->evaluate(space.initial(), 1, seed, nullptr));
}

TEST(BallAcquisitionSettings, AnInlineGaitIsCheckedLikeAGaitFile) {
  const auto error_of = [](const std::string& gait) -> std::string {
    try {
      read_ball_acquisition_settings(task_node("{name: ball_acquisition, gait: " + gait + "}"),
                                     kConfigs);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  std::string one_short = inline_learned_gait();
  one_short.replace(one_short.find("front_locus_height: 4, "), 23, "");
  EXPECT_NE(error_of(one_short).find("front_locus_height"), std::string::npos) << one_short;
  std::string too_high = inline_learned_gait();
  too_high.replace(too_high.find("front_locus_height: 4"), 21, "front_locus_height: 400");
  EXPECT_NE(error_of(too_high).find("gait.front_locus_height"), std::string::npos)
      << error_of(too_high);
  EXPECT_NE(error_of("[1, 2]").find("a policy file's path or the policy inline"),
            std::string::npos);
  EXPECT_NE(error_of("no-such-gait.yaml").find("which does not exist"), std::string::npos);
}

TEST(BallAcquisition, TheInitialPolicyFileIsTableIII) {
  const Policy p = read_policy_file(initial_acquisition_path(), acquisition_space());
  const AcquisitionParams a = AcquisitionParams::from_policy(acquisition_space(), p);
  EXPECT_EQ(a.slowdown_dist, 200);
  EXPECT_EQ(a.slowdown_factor, 0.8);
  EXPECT_EQ(a.capture_angle, 15);
  EXPECT_EQ(a.capture_dist, 110);
  EXPECT_EQ(a.turn_cutoff, 90);
  EXPECT_EQ(acquisition_space().initial(), p);
}

TEST(BallAcquisition, AnEvaluationIsTheSameOnAFreshAndOnAReusedRobot) {
  const Policy p = acquisition_space().initial();
  const Seed seed = Seed(7).child("evaluate").child(0);
  const auto fresh = task().make_worker()->evaluate(p, 2, seed, nullptr);
  auto reused = task().make_worker();
  reused->evaluate(p, 1, Seed(99), nullptr);  // something else first
  const auto again = reused->evaluate(p, 2, seed, nullptr);
  ASSERT_EQ(fresh.size(), 2u);
  EXPECT_EQ(fresh, again);
  for (const TrialOutcome& t : fresh) {
    EXPECT_TRUE(t.value == 0 || t.value == 1);
    EXPECT_GT(t.robot_seconds, 1.0);
    EXPECT_LE(t.robot_seconds, task().settings().time_limit_s + 20);
    EXPECT_TRUE(t.detail.contains("near_wall"));
    EXPECT_TRUE(t.detail.contains("ball_wall_mm"));
    EXPECT_FALSE(t.detail.contains("unstable"));  // MuJoCo never warns on the real scene
    EXPECT_EQ(t.detail["near_wall"].get<bool>(), t.detail["ball_wall_mm"].get<double>() < 200);
    if (t.detail["attempted"].get<bool>()) {
      EXPECT_TRUE(t.detail.contains("time_to_attempt_s"));
    }
  }
  // A different seed is a different world.
  const auto other = task().make_worker()->evaluate(p, 1, Seed(8), nullptr);
  EXPECT_NE(other[0].detail["ball_wall_mm"], fresh[0].detail["ball_wall_mm"]);
}

TEST(BallAcquisition, TheUnderChinRewardCountsOnlyCapturesUnderTheChin) {
  // Random search's crawl (docs/results/acquisition.md, "What the crawl's capture is") on the
  // hand-tuned gait: the sensor reports captures whose ball is a head's length out. With the
  // under-chin reward the same trials (the kick follows the sensor either way) are worth nothing.
  const ParameterSpace& space = acquisition_space();
  Policy crawl = space.initial();
  const std::vector<double> values = {548, 0.093, 16, 129, 145};
  for (std::size_t i = 0; i < values.size(); ++i) crawl[static_cast<Eigen::Index>(i)] = values[i];
  const auto oracle =
      make_task(task_node("{name: ball_acquisition, gait: gait-initial.yaml, reward: under_chin}"),
                space, kConfigs);
  const Seed seed = Seed(11).child("evaluate").child(0);
  const auto sensed = task().make_worker()->evaluate(crawl, 4, seed, nullptr);
  const auto truth = oracle->make_worker()->evaluate(crawl, 4, seed, nullptr);
  ASSERT_EQ(sensed.size(), 4u);
  ASSERT_EQ(truth.size(), 4u);
  int sensor_captures = 0;
  for (std::size_t k = 0; k < sensed.size(); ++k) {
    // The same trial: only its value differs.
    EXPECT_EQ(sensed[k].detail, truth[k].detail) << "trial " << k;
    EXPECT_EQ(truth[k].value, truth[k].detail["captured_under_chin"].get<bool>() ? 1.0 : 0.0);
    EXPECT_EQ(sensed[k].detail["captured_under_chin"].get<bool>(), false) << "trial " << k;
    sensor_captures += sensed[k].value > 0.5;
    EXPECT_EQ(truth[k].value, 0.0) << "trial " << k;
  }
  EXPECT_GT(sensor_captures, 0) << "the crawl's head-on-ball captures";
}

// A trial in which MuJoCo warns is ended as lost and flagged, and the robot is put back where the
// trial began: here on a copy of models/ whose constraint buffer holds 42 rows (the real scene's
// trials use up to 51), so that the robot walks for seconds before a step needs more.
TEST(BallAcquisition, ATrialInWhichMuJoCoWarnsIsLostAndFlagged) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("laylearn_small_buffer_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::copy(fs::path(LAYLEARN_SOURCE_DIR) / "models", dir, fs::copy_options::recursive);
  std::string scene;
  {
    std::ifstream in(dir / "scene.xml");
    scene.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string size = "<size nconmax=\"100\" njmax=\"500\"/>";
  const std::size_t at = scene.find(size);
  ASSERT_NE(at, std::string::npos) << "models/scene.xml's <size> line";
  scene.replace(at, size.size(), "<size nconmax=\"100\" njmax=\"42\"/>");
  std::ofstream(dir / "scene.xml") << scene;

  BallAcquisitionSettings s = read_ball_acquisition_settings(
      task_node("{name: ball_acquisition, gait: gait-initial.yaml}"), kConfigs);
  s.scene = (dir / "scene.xml").string();
  const BallAcquisition small(acquisition_space(), s);
  fs::remove_all(dir);
  const Seed seed = Seed(7).child("evaluate").child(0);
  // MuJoCo's own warning goes to stderr as one laylearn line, not to stdout (where a --json
  // result goes) nor to a MUJOCO_LOG.TXT in the working directory.
  fs::remove("MUJOCO_LOG.TXT");
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const auto trials =
      small.make_worker()->evaluate(acquisition_space().initial(), 3, seed, nullptr);
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_NE(err.find("laylearn: MuJoCo warning: Pre-allocated constraint buffer is full"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists("MUJOCO_LOG.TXT"));
  ASSERT_EQ(trials.size(), 3u);
  for (const TrialOutcome& t : trials) {
    EXPECT_EQ(t.value, 0.0);
    EXPECT_TRUE(t.detail.value("unstable", false));
    EXPECT_FALSE(t.detail["fell"].get<bool>());
    EXPECT_FALSE(t.detail["timed_out"].get<bool>());
  }
  // The first trial walked toward the ball for seconds before the warning, yet the next ones
  // start from the same world: robot and ball were put back.
  EXPECT_GT(trials[0].robot_seconds, 1.0);
  for (std::size_t k = 1; k < trials.size(); ++k) {
    EXPECT_EQ(trials[k].detail["start_ball_distance_mm"],
              trials[0].detail["start_ball_distance_mm"]);
    EXPECT_EQ(trials[k].detail["ball_wall_mm"], trials[0].detail["ball_wall_mm"]);
  }
  const auto summary = small.summarise(trials)["ball_acquisition"];
  EXPECT_EQ(summary["unstable"], 3);
  EXPECT_EQ(summary["successes"], 0);
  // The same trials on the real scene carry no such key, nor does their summary.
  EXPECT_FALSE(task()
                   .summarise(task().make_worker()->evaluate(acquisition_space().initial(), 1, seed,
                                                             nullptr))["ball_acquisition"]
                   .contains("unstable"));
}

TEST(BallAcquisition, ASpaceWithoutTheFiveParametersIsRefused) {
  const ParameterSpace wrong({{"x", "", 0, 1, -1, 1}});
  EXPECT_THROW(
      make_task(task_node("{name: ball_acquisition, gait: gait-initial.yaml}"), wrong, kConfigs),
      InputError);
}

TEST(AcquisitionTraceStore, TakeNumberedNumbersTheTrialsOnAcrossEvaluations) {
  AcquisitionTraceStore store;
  store.put(7, "{\"t\":0,\"trial\":0}\n{\"t\":1,\"trial\":1}\n{\"t\":2,\"trial\":1}\n");
  store.put(9, "{\"t\":0,\"trial\":0}\n");
  int next = 0;
  EXPECT_EQ(store.take_numbered(7, next),
            "{\"t\":0,\"trial\":0}\n{\"t\":1,\"trial\":1}\n{\"t\":2,\"trial\":1}\n");
  EXPECT_EQ(next, 2);
  EXPECT_EQ(store.take_numbered(9, next), "{\"t\":0,\"trial\":2}\n");
  EXPECT_EQ(next, 3);
  EXPECT_EQ(store.take_numbered(9, next), "");  // taken once
  EXPECT_EQ(next, 3);
}

}  // namespace
}  // namespace laylearn
