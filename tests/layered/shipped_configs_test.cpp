// Every learn config shipped in configs/ reads, and its task and learner can be built: the
// experiments are data, and this keeps them from going stale.
#include <gtest/gtest.h>

#include <unistd.h>
#include <map>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "compare/comparison_plan.hpp"
#include "layered/experiment.hpp"
#include "runs/learn_config.hpp"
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
                                           "acquisition.yaml", "acquisition-initial-gait.yaml",
                                           "acquisition-wide.yaml"));

// configs/acquisition-wide.yaml is configs/acquisition.yaml with every increment three times Table
// II's: the same task, learner, trials and budget, the same initial policy and bounds.
TEST(ShippedConfig, TheWideAcquisitionConfigDiffersOnlyInItsIncrements) {
  const std::string dir = std::string(LAYLEARN_SOURCE_DIR) + "/configs/";
  const LearnConfig paper = read_learn_config(dir + "acquisition.yaml");
  const LearnConfig wide = read_learn_config(dir + "acquisition-wide.yaml");
  EXPECT_EQ(to_yaml_text(wide.task.yaml()), to_yaml_text(paper.task.yaml()));
  EXPECT_EQ(to_yaml_text(wide.learner.yaml()), to_yaml_text(paper.learner.yaml()));
  EXPECT_EQ(wide.seed, paper.seed);
  EXPECT_EQ(wide.final_trials, paper.final_trials);
  EXPECT_EQ(wide.trials_per_policy, paper.trials_per_policy);
  EXPECT_EQ(wide.budget.iterations, paper.budget.iterations);
  ASSERT_EQ(wide.space.size(), paper.space.size());
  for (std::size_t i = 0; i < paper.space.size(); ++i) {
    const Dimension &p = paper.space[i], &w = wide.space[i];
    EXPECT_EQ(w.name, p.name);
    EXPECT_EQ(w.initial, p.initial) << p.name;
    EXPECT_EQ(w.lower, p.lower) << p.name;
    EXPECT_EQ(w.upper, p.upper) << p.name;
    EXPECT_NEAR(w.increment, 3 * p.increment, 1e-12) << p.name;
  }
}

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

// The learner settings shipped for `laylearn compare --learners-config` fit their layer: every
// learner of the registry can be planned on it, and every batch learner asks the layer's t
// policies per iteration (Kohl & Stone's 15 on the gait, Fidelman & Stone's 8 on acquisition),
// so one iteration is the same batch for the robots whatever the learner.
struct ShippedLearners {
  std::string name, config, learners_config;
  std::int64_t budget;
  int batch;
};
void PrintTo(const ShippedLearners& s, std::ostream* os) { *os << s.config << " with " << s.learners_config; }

class ShippedLearnersConfig : public ::testing::TestWithParam<ShippedLearners> {};

TEST_P(ShippedLearnersConfig, PlansEveryLearnerWithTheLayersBatch) {
  const std::string dir = std::string(LAYLEARN_SOURCE_DIR) + "/configs/";
  CompareRequest r;
  r.config = dir + GetParam().config;
  r.learners = learner_names();
  r.seeds = 3;
  r.budget_trials = GetParam().budget;
  r.learners_config = dir + GetParam().learners_config;
  const ComparePlan plan = make_compare_plan(r);
  ASSERT_EQ(plan.learners.size(), learner_names().size());
  for (std::size_t i = 0; i < plan.learners.size(); ++i) {
    const nlohmann::json& s = plan.learner_settings[i];
    if (plan.learners[i] == "nelder_mead") continue;  // its steps ask 1 to n + 1 policies
    ASSERT_TRUE(s.contains("policies_per_iteration")) << plan.learners[i];
    EXPECT_EQ(s["policies_per_iteration"], GetParam().batch) << plan.learners[i];
  }
}

INSTANTIATE_TEST_SUITE_P(
    Configs, ShippedLearnersConfig,
    ::testing::Values(ShippedLearners{"Gait", "gait.yaml", "learners-gait.yaml", 1035, 15},
                      ShippedLearners{"Acquisition", "acquisition-initial-gait.yaml",
                                      "learners-acquisition.yaml", 768, 8}),
    [](const ::testing::TestParamInfo<ShippedLearners>& p) { return p.param.name; });

// The paper's stack (and its demonstration budget) pass the stack's up-front validation: every
// layer's task and learner built, the acquisition task handed a gait-layer result.
class ShippedExperiment : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedExperiment, PassesTheStacksUpFrontChecks) {
  const Experiment e = read_experiment(std::string(LAYLEARN_SOURCE_DIR) + "/configs/" + GetParam());
  ASSERT_EQ(e.layers.size(), 2u);
  EXPECT_EQ(e.layers[0].name, "gait");
  EXPECT_EQ(e.layers[1].name, "acquisition");
  ASSERT_EQ(e.layers[1].uses.size(), 1u);
  EXPECT_EQ(e.layers[1].uses[0].layer, "gait");
  EXPECT_EQ(e.layers[1].uses[0].setting, "gait");
  const YAML::Node resolved = check_experiment(e);
  EXPECT_EQ(resolved["layers"].size(), 2u);
}

// The check's stand-in results go in a folder from mkdtemp: folders someone made beforehand at
// the names the check once used (laylearn-check-<pid>-<n>) are neither used nor removed, and
// the check leaves nothing behind.
TEST(ShippedExperiment, TheCheckUsesAFreshTemporaryFolderAndRemovesIt) {
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
                                    ("laylearn-mkdtemp-test-" + std::to_string(::getpid()));
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  for (int n = 0; n < 64; ++n) {
    const auto planted = tmp / ("laylearn-check-" + std::to_string(::getpid()) + "-" + std::to_string(n));
    std::filesystem::create_directories(planted);
    std::ofstream(planted / "paper.yaml") << "planted\n";
  }
  const char* old = std::getenv("TMPDIR");
  const std::string saved = old ? old : "";
  ::setenv("TMPDIR", tmp.c_str(), 1);
  const Experiment e = read_experiment(std::string(LAYLEARN_SOURCE_DIR) + "/configs/paper-quick.yaml");
  EXPECT_EQ(check_experiment(e)["layers"].size(), 2u);
  if (old) ::setenv("TMPDIR", saved.c_str(), 1); else ::unsetenv("TMPDIR");
  std::size_t entries = 0;
  for (const auto& d : std::filesystem::directory_iterator(tmp)) {
    ++entries;
    std::ifstream in(d.path() / "paper.yaml");
    std::string text;
    std::getline(in, text);
    EXPECT_EQ(text, "planted") << d.path();
  }
  EXPECT_EQ(entries, 64u);
  std::filesystem::remove_all(tmp);
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedExperiment,
                         ::testing::Values("paper.yaml", "paper-quick.yaml",
                                           "paper-overlapping.yaml"));

// configs/overlapping.yaml: the paper's layers with the sequential acquisition layer beside one of
// each overlapping form on the gait's two body heights, every acquisition layer the paper's.
TEST(ShippedExperiment, TheOverlappingStackHasEachFormOnTheBodyHeights) {
  const std::string dir = std::string(LAYLEARN_SOURCE_DIR) + "/configs/";
  const Experiment paper = read_experiment(dir + "paper.yaml");
  const Experiment e = read_experiment(dir + "overlapping.yaml");
  ASSERT_EQ(e.layers.size(), 5u);
  std::map<std::string, const Layer*> by_name;
  for (const Layer& l : e.layers) by_name[l.name] = &l;
  for (const char* name : {"acquisition", "acquisition_reopened", "acquisition_concurrent"}) {
    ASSERT_TRUE(by_name.contains(name)) << name;
    EXPECT_EQ(by_name[name]->config.space, paper.layers[1].config.space) << name;
    EXPECT_EQ(by_name[name]->config.budget.iterations, paper.layers[1].config.budget.iterations);
  }
  EXPECT_TRUE(by_name["acquisition"]->reopen.empty());
  EXPECT_EQ(by_name["acquisition_reopened"]->reopen.at(0).parameters.size(), 2u);
  EXPECT_TRUE(by_name["acquisition_concurrent"]->concurrent.has_value());
  ASSERT_TRUE(by_name.contains("gait_refined"));
  EXPECT_EQ(by_name["gait_refined"]->refine->in, "acquisition");
  EXPECT_EQ(by_name["gait_refined"]->reopen.at(0).parameters.size(), 2u);
  EXPECT_EQ(check_experiment(e)["layers"].size(), 5u);
}

// configs/paper-overlapping.yaml is configs/paper.yaml with the gait's two body heights re-opened
// in the acquisition layer, with the gait space's increments and bounds; the layers are the same.
TEST(ShippedExperiment, TheOverlappingPaperStackReopensTheBodyHeightsOnly) {
  const std::string dir = std::string(LAYLEARN_SOURCE_DIR) + "/configs/";
  const Experiment paper = read_experiment(dir + "paper.yaml");
  const Experiment overlapping = read_experiment(dir + "paper-overlapping.yaml");
  ASSERT_EQ(overlapping.layers.size(), 2u);
  EXPECT_TRUE(overlapping.layers[0].reopen.empty());
  ASSERT_EQ(overlapping.layers[1].reopen.size(), 1u);
  const LayerReopen& r = overlapping.layers[1].reopen[0];
  EXPECT_EQ(r.layer, "gait");
  EXPECT_EQ(r.setting, "gait");
  ASSERT_EQ(r.parameters.size(), 2u);
  const ParameterSpace& gait = paper.layers[0].config.space;
  for (std::size_t i = 0; i < 2; ++i) {
    const Dimension& d = r.parameters[i];
    const Dimension& g = gait[*gait.index_of(d.name)];
    EXPECT_EQ(d.name, i == 0 ? "front_body_height" : "rear_body_height");
    EXPECT_EQ(d.increment, g.increment);
    EXPECT_EQ(d.lower, g.lower);
    EXPECT_EQ(d.upper, g.upper);
  }
  const YAML::Node a = check_experiment(paper);
  YAML::Node b = check_experiment(overlapping);
  b["layers"][1].remove("reopen");
  EXPECT_EQ(to_yaml_text(a), to_yaml_text(b));
}

TEST(ShippedExperiment, ThePaperStackHasTheLayersOfTheTwoLearnConfigs) {
  const std::string dir = std::string(LAYLEARN_SOURCE_DIR) + "/configs/";
  const Experiment e = read_experiment(dir + "paper.yaml");
  const LearnConfig gait = read_learn_config(dir + "gait.yaml");
  const LearnConfig acq = read_learn_config(dir + "acquisition.yaml");
  for (const auto& [layer, config] : {std::pair{&e.layers[0], &gait}, std::pair{&e.layers[1], &acq}}) {
    EXPECT_EQ(layer->config.space, config->space) << layer->name;
    EXPECT_EQ(layer->config.trials_per_policy, config->trials_per_policy) << layer->name;
    EXPECT_TRUE(layer->config.budget.iterations == config->budget.iterations) << layer->name;
    EXPECT_EQ(layer->config.final_trials, config->final_trials) << layer->name;
    const auto a = make_learner(layer->config.learner, layer->config.space, Seed(1));
    const auto b = make_learner(config->learner, config->space, Seed(1));
    EXPECT_EQ(a->settings(), b->settings()) << layer->name;
  }
}

}  // namespace
}  // namespace laylearn
