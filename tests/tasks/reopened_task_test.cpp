#include "tasks/reopened_task.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "core/errors.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

// The shifted quadratic's optimum is (1 + a, b) for the lower policy (a, b) (offset x: 1): the
// upper layer's own x, y and, re-opened, the lower layer's a.
const ParameterSpace kJoint({{"x", "mm", 0, 1, -10, 10},
                             {"y", "deg", 0, 1, -10, 10},
                             {"lower.a", "mm", 2.5, 0.5, -6, 6}});
const ParameterSpace kOwn({{"x", "mm", 0, 1, -10, 10}, {"y", "deg", 0, 1, -10, 10}});

class ReopenedTaskTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("laylearn-reopened-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "lower.yaml") << "policy:\n  a: 2.5\n  b: -4\nscore: 0.5\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::unique_ptr<Task> task(const std::string& yaml, const ParameterSpace& space = kJoint) {
    return make_task(ConfigNode::parse(yaml, "t.yaml"), space, dir_);
  }
  std::string error_of(const std::string& yaml, const ParameterSpace& space = kJoint) {
    try {
      task(yaml, space);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  fs::path dir_;
};

constexpr const char* kTask =
    "{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}, "
    "noise_sd: 0.5, reopen: {lower: [a]}}";

TEST_F(ReopenedTaskTest, ATrialIsTheInnerTasksTrialHandedTheLowerPolicyWithThePolicysValues) {
  const auto t = task(kTask);
  EXPECT_EQ(t->name(), "shifted_quadratic");
  EXPECT_EQ(t->space(), kJoint);
  // (x, y, a) = (1, 0, 5): the same trials as the task built on the lower policy (5, -4).
  const auto trials = t->make_worker()->evaluate(Eigen::Vector3d(1, 0, 5), 4, Seed(3), nullptr);
  const auto inner = make_task(
      ConfigNode::parse("{name: shifted_quadratic, lower: {a: 5, b: -4}, offset: {x: 1}, "
                        "shift: {x: a, y: b}, noise_sd: 0.5}",
                        "i.yaml"),
      kOwn, dir_);
  EXPECT_EQ(trials, inner->make_worker()->evaluate(Eigen::Vector2d(1, 0), 4, Seed(3), nullptr));
  // Hand-worked without noise: the optimum (1 + 5, -4), so a trial at (1, 0) is -(25 + 16).
  const auto exact = task(
      "{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}, "
      "reopen: {lower: [a]}}");
  const auto worker = exact->make_worker();
  EXPECT_EQ(worker->evaluate(Eigen::Vector3d(1, 0, 5), 1, Seed(1), nullptr)[0].value, -41.0);
  // The same worker for another lower value: (1 + 0, -4), so -(0 + 16); and back again.
  EXPECT_EQ(worker->evaluate(Eigen::Vector3d(1, 0, 0), 1, Seed(1), nullptr)[0].value, -16.0);
  EXPECT_EQ(worker->evaluate(Eigen::Vector3d(1, 0, 5), 1, Seed(1), nullptr)[0].value, -41.0);
}

TEST_F(ReopenedTaskTest, WorkersOnSeveralThreadsGiveWhatOneWorkerGives) {
  const auto t = task(kTask);
  std::vector<std::vector<TrialOutcome>> got(4);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&, k] {
      const auto w = t->make_worker();
      got[k] = w->evaluate(Eigen::Vector3d(k, 1, k - 2.0), 6, Seed(9).child(k), nullptr);
    });
  }
  for (std::thread& th : threads) th.join();
  const auto one = t->make_worker();
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(got[k], one->evaluate(Eigen::Vector3d(k, 1, k - 2.0), 6, Seed(9).child(k), nullptr));
  }
}

TEST_F(ReopenedTaskTest, RefusesWhatCannotBeReopenedNamingTheKey) {
  const std::string base =
      "{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}, ";
  EXPECT_NE(error_of(base + "reopen: {offset: [a]}}")
                .find("key 'reopen.offset': expected a setting through which task "
                      "'shifted_quadratic' takes a lower-layer result: one of {lower}"),
            std::string::npos);
  EXPECT_NE(error_of(base + "reopen: {lower: [c]}}")
                .find("expected a parameter of the lower policy {a, b} (in "),
            std::string::npos);
  EXPECT_NE(error_of(base + "reopen: {lower: [b]}}")
                .find("expected a dimension 'lower.b' in the space"),
            std::string::npos);
  EXPECT_NE(error_of(base + "reopen: {lower: [a, a]}}").find("'a' again"), std::string::npos);
  EXPECT_NE(error_of(base + "reopen: {lower: []}}").find("a list of one or more parameters"),
            std::string::npos);
  EXPECT_NE(error_of(base + "reopen: {}}").find("a map {setting: [parameter, ...]}"),
            std::string::npos);
  EXPECT_NE(error_of(base + "reopen: {lower: [a]}}",
                     ParameterSpace({{"lower.a", "mm", 2.5, 0.5, -6, 6}}))
                .find("a space of re-opened parameters only"),
            std::string::npos);
  // A task that takes no lower results has nothing to re-open.
  EXPECT_NE(error_of("{name: noisy_quadratic, reopen: {lower: [a]}}")
                .find("one of {}"),
            std::string::npos);
  // The inner task still checks its own settings.
  EXPECT_NE(error_of(base + "colour: red, reopen: {lower: [a]}}").find("colour"),
            std::string::npos);
}

// `hold:`: the task's own parameters fixed at a learned policy, only the re-opened ones in the
// space (previous learned layer refinement).
TEST_F(ReopenedTaskTest, AHeldPolicysTrialIsTheInnerTasksTrialOnThatPolicy) {
  std::ofstream(dir_ / "upper.yaml") << "policy:\n  x: 3\n  y: -1.5\nscore: -2\n";
  const ParameterSpace lower_only({{"lower.a", "mm", 2.5, 0.5, -6, 6}});
  const auto t = task(
      "{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}, "
      "noise_sd: 0.5, reopen: {lower: [a]}, hold: upper.yaml}",
      lower_only);
  EXPECT_EQ(t->space(), lower_only);
  // a = 1: the trials of the inner task on the lower policy (1, -4) at (x, y) = (3, -1.5).
  const auto trials =
      t->make_worker()->evaluate(Eigen::VectorXd::Constant(1, 1.0), 5, Seed(4), nullptr);
  const auto inner =
      make_task(ConfigNode::parse("{name: shifted_quadratic, lower: {a: 1, b: -4}, offset: {x: 1}, "
                                  "shift: {x: a, y: b}, noise_sd: 0.5}",
                                  "i.yaml"),
                kOwn, dir_);
  EXPECT_EQ(trials, inner->make_worker()->evaluate(Eigen::Vector2d(3, -1.5), 5, Seed(4), nullptr));
  // The split: the held policy is the task's own part, the lower one carries the learned a.
  const ReopenedSplit split = split_reopened_policy(
      ConfigNode::parse("{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, "
                        "shift: {x: a, y: b}, reopen: {lower: [a]}, hold: upper.yaml}",
                        "t.yaml"),
      lower_only, Eigen::VectorXd::Constant(1, 1.0), dir_);
  EXPECT_EQ(split.own_space.names(), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(split.own, Eigen::Vector2d(3, -1.5));
  ASSERT_EQ(split.lowers.size(), 1u);
  EXPECT_EQ(split.lowers[0].policy,
            (std::vector<std::pair<std::string, double>>{{"a", 1.0}, {"b", -4.0}}));
  // A space may also learn some of the held parameters (the seam of two independently learned
  // layers): (x, a) = (2, 1) runs the inner task at (2, -1.5), the held y, on the lower (1, -4).
  const ParameterSpace seam({{"x", "mm", 3, 1, -10, 10}, {"lower.a", "mm", 2.5, 0.5, -6, 6}});
  const auto joined = task(
      "{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}, "
      "noise_sd: 0.5, reopen: {lower: [a]}, hold: upper.yaml}",
      seam);
  EXPECT_EQ(joined->make_worker()->evaluate(Eigen::Vector2d(2, 1), 5, Seed(4), nullptr),
            inner->make_worker()->evaluate(Eigen::Vector2d(2, -1.5), 5, Seed(4), nullptr));
  // What the space learns must be a held parameter or a re-opened one.
  const std::string base =
      "{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}, "
      "reopen: {lower: [a]}, ";
  const std::string error =
      error_of(base + "hold: upper.yaml}",
               ParameterSpace({{"z", "mm", 0, 1, -10, 10}, {"lower.a", "mm", 2.5, 0.5, -6, 6}}));
  EXPECT_NE(error.find("key 'hold': expected a held policy with every own parameter the space "
                       "learns: one of {x, y}"),
            std::string::npos)
      << error;
  EXPECT_NE(error_of(base + "hold: missing.yaml}", lower_only).find("hold"), std::string::npos);
}

// `concurrent:`: each candidate's lower policy is also run in the lower layer's own task, one
// trial per `every` trials of the layer's, attached to trials 0, every, ... (their robot time
// added), and the score is the task's own plus weight times the lower task's.
TEST_F(ReopenedTaskTest, AConcurrentTaskScoresTheLowerPolicyInItsOwnTaskToo) {
  const std::string lower_task = "{name: noisy_quadratic, optimum: {a: 3, b: -2}, noise_sd: 0.5}";
  const std::string lower_space =
      "[{name: a, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}, "
      "{name: b, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}]";
  const auto t = task(
      "{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}, "
      "noise_sd: 0.5, reopen: {lower: [a]}, concurrent: {lower: {task: " +
      lower_task + ", space: " + lower_space + ", every: 2, weight: 0.5}}}");
  // (x, y, a) = (1, 0, 5): the inner task's 5 trials on the lower (5, -4), and 3 trials of the
  // lower task at (5, -4) from the evaluation's seed's child "concurrent", "lower".
  const auto got = t->make_worker()->evaluate(Eigen::Vector3d(1, 0, 5), 5, Seed(3), nullptr);
  const auto inner =
      make_task(ConfigNode::parse("{name: shifted_quadratic, lower: {a: 5, b: -4}, offset: {x: 1}, "
                                  "shift: {x: a, y: b}, noise_sd: 0.5}",
                                  "i.yaml"),
                kOwn, dir_);
  const auto upper = inner->make_worker()->evaluate(Eigen::Vector2d(1, 0), 5, Seed(3), nullptr);
  const auto own_task =
      make_task(ConfigNode::parse(lower_task, "l.yaml"),
                ParameterSpace({{"a", "mm", 0, 0.5, -10, 10}, {"b", "mm", 0, 0.5, -10, 10}}), dir_);
  const auto lower = own_task->make_worker()->evaluate(
      Eigen::Vector2d(5, -4), 3, Seed(3).child("concurrent").child("lower"), nullptr);
  ASSERT_EQ(got.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(got[k].value, upper[k].value);
    const bool attached = k % 2 == 0;
    EXPECT_EQ(got[k].detail.contains("concurrent"), attached) << k;
    if (!attached) continue;
    EXPECT_EQ(TrialOutcome::from_json(got[k].detail["concurrent"]["lower"]), lower[k / 2]);
    EXPECT_EQ(got[k].robot_seconds, upper[k].robot_seconds + lower[k / 2].robot_seconds);
  }
  EXPECT_DOUBLE_EQ(t->aggregate(got), inner->aggregate(upper) + 0.5 * own_task->aggregate(lower));
  EXPECT_EQ(t->score_unit(),
            inner->score_unit() + " + 0.5 x " + own_task->score_unit() + " (lower)");
  // Its summary: the inner task's, with this score and unit, and the lower task's own summary
  // of the attached trials.
  const nlohmann::ordered_json sum = t->summarise(got);
  EXPECT_EQ(sum["score"].get<double>(), t->aggregate(got));
  EXPECT_EQ(sum["score_unit"], t->score_unit());
  EXPECT_EQ(sum["mean_value"].get<double>(), inner->summarise(upper)["mean_value"].get<double>());
  EXPECT_EQ(sum["concurrent"]["lower"], own_task->summarise(lower));
  // The lower space may be a file beside the config; neither or both is refused.
  std::ofstream(dir_ / "lower-space.yaml") << lower_space << "\n";
  const auto from_file = task(
      "{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}, "
      "noise_sd: 0.5, reopen: {lower: [a]}, concurrent: {lower: {task: " +
      lower_task + ", space_file: lower-space.yaml, every: 2, weight: 0.5}}}");
  EXPECT_EQ(from_file->make_worker()->evaluate(Eigen::Vector3d(1, 0, 5), 5, Seed(3), nullptr), got);
  EXPECT_NE(error_of("{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, "
                     "y: b}, reopen: {lower: [a]}, concurrent: {lower: {task: " +
                     lower_task + ", every: 2, weight: 0.5}}}")
                .find("one of space (a list of dimensions) or space_file"),
            std::string::npos);
  // Refused: a setting not re-opened, a bad every or weight.
  const std::string base =
      "{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}, "
      "reopen: {lower: [a]}, concurrent: ";
  EXPECT_NE(error_of(base + "{gait: {task: " + lower_task + ", space: " + lower_space +
                     ", every: 1, weight: 1}}}")
                .find("a setting whose parameters `reopen:` re-opens"),
            std::string::npos);
  EXPECT_NE(error_of(base + "{lower: {task: " + lower_task + ", space: " + lower_space +
                     ", every: 0, weight: 1}}}")
                .find("a whole number from 1"),
            std::string::npos);
  EXPECT_NE(error_of(base + "{lower: {task: " + lower_task + ", space: " + lower_space +
                     ", every: 1, weight: -1}}}")
                .find("a number >= 0"),
            std::string::npos);
}

}  // namespace
}  // namespace laylearn
