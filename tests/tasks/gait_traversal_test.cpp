// The gait traversal task: a real, deterministic timed walk between the landmarks.
#include "tasks/gait_traversal.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "robot/gait_file.hpp"

namespace laylearn {
namespace {

std::unique_ptr<Task> task(const std::string& yaml = "{name: gait_traversal}") {
  return make_gait_traversal(ConfigNode::parse(yaml, "task.yaml"), gait_space(), configs_dir());
}

TEST(GaitTraversal, TheInitialGaitIsTimedAtAPlausibleSpeedAndRepeatsExactly) {
  const auto t = task();
  auto a = t->make_worker();
  auto b = t->make_worker();
  const Policy p = gait_space().initial();
  int calls = 0;
  const auto first = a->evaluate(p, 3, Seed(5), [&](int k, const TrialOutcome&) { EXPECT_EQ(k, calls++); });
  EXPECT_EQ(calls, 3);
  ASSERT_EQ(first.size(), 3u);
  for (const auto& o : first) {
    EXPECT_GT(o.value, 150.0);
    EXPECT_LT(o.value, 350.0);
    EXPECT_FALSE(o.detail["fell"].get<bool>());
    // The robot's own timing (noisy localisation) is close to the truth.
    EXPECT_NEAR(o.value, o.detail["true_speed_mm_s"].get<double>(), 0.1 * o.value);
    // A traversal takes its timed stretch plus run-up and (after the first) the turn.
    EXPECT_GT(o.robot_seconds, 1600.0 / o.value);
  }
  EXPECT_NE(first[0].detail["direction"], first[1].detail["direction"]);
  // A worker that ran something else first gives the same outcomes: evaluations are pure.
  b->evaluate(p, 1, Seed(99), nullptr);
  EXPECT_EQ(b->evaluate(p, 3, Seed(5), nullptr), first);
}

TEST(GaitTraversal, AGaitThatCannotWalkScoresTheDistanceCoveredOverTheLimit) {
  const auto t = task("{name: gait_traversal, time_limit_s: 4}");
  Policy p = gait_space().initial();
  p[static_cast<Eigen::Index>(*gait_space().index_of("locus_length"))] = 0.0;  // steps in place
  const auto out = t->make_worker()->evaluate(p, 3, Seed(1), nullptr);
  ASSERT_EQ(out.size(), 3u);
  for (const TrialOutcome& o : out) {
    EXPECT_TRUE(o.detail["timed_out"].get<bool>());
    EXPECT_LT(o.value, 20.0);
    EXPECT_GE(o.value, 0.0);
    EXPECT_NEAR(o.value, o.detail["timed_mm"].get<double>() / 4.0, 1e-9);
    EXPECT_FALSE(o.detail.contains("true_speed_mm_s"));
  }
}

// Every traversal starts behind its own start line, also one that follows a time-out: the
// robot is put back at the start. (Left where it stood, mid-field after 5 s of the initial gait,
// the way back would begin inside the timed stretch, or past both lines if it never left the
// start, and be timed far faster than the gait walks.)
TEST(GaitTraversal, ATraversalAfterATimeOutStartsBehindItsStartLine) {
  const auto t = task("{name: gait_traversal, time_limit_s: 5}");
  const auto out = t->make_worker()->evaluate(gait_space().initial(), 3, Seed(2), nullptr);
  ASSERT_EQ(out.size(), 3u);
  for (const TrialOutcome& o : out) {
    EXPECT_TRUE(o.detail["timed_out"].get<bool>());  // 5 s is too short for 1900 mm
    EXPECT_LT(o.detail["start_progress_mm"].get<double>(), -800.0);
    EXPECT_NEAR(o.detail["start_progress_mm"].get<double>(), -1100.0, 100.0);
    EXPECT_LT(o.value, 300.0);
  }
}

TEST(GaitTraversal, RefusesBadSettings) {
  EXPECT_THROW(task("{name: gait_traversal, colour: red}"), InputError);
  EXPECT_THROW(task("{name: gait_traversal, time_limit_s: 0}"), InputError);
  EXPECT_THROW(task("{name: gait_traversal, turnaround_mm: 700}"), InputError);
  try {
    task("{name: gait_traversal, turnaround_mm: 1500}");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("turnaround_mm"), std::string::npos) << e.what();
  }
  for (const std::string key : {"perception", "scene"}) {
    try {
      task("{name: gait_traversal, " + key + ": no-such-file.yaml}");
      FAIL() << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("key '" + key + "': expected an existing"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("no-such-file.yaml', which does not exist"),
                std::string::npos)
          << e.what();
    }
  }
  const ParameterSpace small({{"x", "", 0, 1, -1, 1}});
  EXPECT_THROW(make_gait_traversal(ConfigNode::parse("{name: gait_traversal}", "t.yaml"), small, "."), InputError);
}

}  // namespace
}  // namespace laylearn
