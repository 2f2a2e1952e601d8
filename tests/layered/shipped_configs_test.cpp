// Every learn config shipped in configs/ reads, and its task and learner can be built: the
// experiments are data, and this keeps them from going stale.
#include <gtest/gtest.h>

#include "layered/learn_config.hpp"
#include "learn/registry.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

class ShippedConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedConfig, ReadsAndBuildsItsTaskAndLearner) {
  const std::string path = std::string(LAYLEARN_SOURCE_DIR) + "/configs/" + GetParam();
  const LearnConfig c = read_learn_config(path);
  const auto task = make_task(c.task, c.space, c.dir());
  ASSERT_NE(task, nullptr);
  EXPECT_EQ(task->space(), c.space);
  const auto learner = make_learner(c.learner, c.space, Seed(c.seed).child(c.layer).child("learner"));
  EXPECT_FALSE(learner->ask().empty());
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedConfig,
                         ::testing::Values("quadratic.yaml", "bernoulli.yaml", "gait.yaml", "gait-demo.yaml",
                                           "acquisition.yaml", "acquisition-initial-gait.yaml"));

TEST(ShippedConfig, TheGaitConfigIsThePapersLayerOne) {
  const LearnConfig c = read_learn_config(std::string(LAYLEARN_SOURCE_DIR) + "/configs/gait.yaml");
  EXPECT_EQ(c.layer, "gait");
  EXPECT_EQ(c.trials_per_policy, 3);  // each policy timed over 3 traversals
  EXPECT_EQ(c.robots, 3);             // three robots at once
  EXPECT_EQ(c.space.size(), 12u);
  EXPECT_EQ(*c.budget.iterations * 15 * 3, 1035);  // "just over 1000 traversals"
  const auto learner = make_learner(c.learner, c.space, Seed(1));
  EXPECT_EQ(learner->ask().size(), 15u);  // t = 15
  EXPECT_EQ(learner->settings()["step_size"], 2.0);
}

}  // namespace
}  // namespace laylearn
