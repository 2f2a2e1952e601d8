#include "runs/learn_config.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "run_fixture.hpp"

namespace laylearn {
namespace {

class LearnConfigTest : public testing::TempDirTest {};

TEST_F(LearnConfigTest, FillsTheDefaultsAndReadsTheSpaceFileBesideTheConfig) {
  std::filesystem::create_directories(dir_ / "exp/spaces");
  write("exp/spaces/two.yaml", "- {name: a, unit: mm, initial: 1, increment: 0.5, lower: 0, upper: 2}\n"
                               "- {name: b, initial: 0, increment: 1, lower: -1, upper: 1}\n");
  const auto file = write("exp/c.yaml",
                          "task: {name: bernoulli, optimum: {a: 1, b: 0}}\n"
                          "space_file: spaces/two.yaml\n"
                          "learner: {name: policy_gradient}\n"
                          "trials_per_policy: 12\n"
                          "budget: {trials: 768}\n");
  const LearnConfig c = read_learn_config(file);
  EXPECT_EQ(c.layer, "bernoulli");
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.robots, 1);
  EXPECT_EQ(c.trials_per_policy, 12);
  EXPECT_EQ(c.final_trials, 12);
  EXPECT_FALSE(c.budget.iterations.has_value());
  EXPECT_EQ(c.budget.trials, 768);
  ASSERT_EQ(c.space.size(), 2u);
  EXPECT_EQ(c.space[0].unit, "mm");
  EXPECT_EQ(c.dir(), dir_ / "exp");

  const YAML::Node resolved = resolved_config(c, {{"step_size", 2.0}, {"include_base", true}});
  EXPECT_EQ(to_yaml_text(resolved),
            "layer: bernoulli\n"
            "seed: 1\n"
            "robots: 1\n"
            "backend: {name: threads}\n"
            "task: {name: bernoulli, optimum: {a: 1, b: 0}}\n"
            "space:\n"
            "  - {name: a, unit: mm, initial: 1, increment: 0.5, lower: 0, upper: 2}\n"
            "  - {name: b, unit: \"\", initial: 0, increment: 1, lower: -1, upper: 1}\n"
            "learner: {name: policy_gradient, include_base: true, step_size: 2}\n"
            "trials_per_policy: 12\n"
            "budget:\n"
            "  trials: 768\n"
            "final_trials: 12\n");
}

TEST_F(LearnConfigTest, ConfigsDifferOnlyInRobotsCountAsTheSame) {
  const YAML::Node a = YAML::Load("{seed: 1, robots: 1, task: {name: q, noise_sd: 2}, space: [{name: x}]}");
  EXPECT_EQ(first_config_difference(a, YAML::Load("{seed: 1, robots: 4, task: {name: q, noise_sd: 2}, space: [{name: x}]}")), "");
  EXPECT_EQ(first_config_difference(a, YAML::Load("{seed: 1, robots: 1, task: {name: q, noise_sd: 3}, space: [{name: x}]}")),
            "task.noise_sd");
  EXPECT_EQ(first_config_difference(a, YAML::Load("{seed: 1, task: {name: q, noise_sd: 2}, space: [{name: y}]}")),
            "space[0].name");
  EXPECT_EQ(first_config_difference(a, YAML::Load("{seed: 1, task: {name: q, noise_sd: 2}, space: [{name: x}], extra: 1}")),
            "extra");
}

TEST_F(LearnConfigTest, RefusesMissingPiecesNamingTheKey) {
  auto error_of = [&](const std::string& text) {
    try {
      read_learn_config(write("c.yaml", text));
    } catch (const InputError& e) {
      return std::string(e.what()).substr((dir_ / "c.yaml").string().size());
    }
    return std::string();
  };
  const std::string rest = "learner: {name: policy_gradient}\ntrials_per_policy: 3\nbudget: {iterations: 2}\n";
  EXPECT_EQ(error_of("task: {name: q}\n" + rest),
            ":1: expected a key 'space' (a list of dimensions) or 'space_file', found neither");
  EXPECT_EQ(error_of("space: [{name: x, initial: 0, increment: 1, lower: 0, upper: 1}]\n" + rest),
            ":1: key 'task': expected a value, found nothing (the key is missing)");
  EXPECT_EQ(error_of("task: {name: q}\nspace: []\n" + rest), ":2: key 'space': expected at least one dimension, found an empty list");
  EXPECT_EQ(error_of("task: {name: q}\nseed: -4\nspace: [{name: x, initial: 0, increment: 1, lower: 0, upper: 1}]\n" + rest),
            ":2: key 'seed': expected a whole number >= 0, found '-4'");
  EXPECT_EQ(error_of("task: {name: q}\nspace: [{name: x, initial: 0, increment: 1, lower: 0, upper: 1}]\n" + rest +
                     "final_trials: 0\n"),
            ":6: key 'final_trials': expected a whole number from 1 to 1000000, found '0'");
  EXPECT_EQ(error_of("task: {name: q}\nspace_file: nowhere.yaml\n" + rest),
            ":2: key 'space_file': expected an existing parameter space file (relative to the "
            "config), found '" +
                (dir_ / "nowhere.yaml").string() + "', which does not exist");
}

// A file of secrets (a .env, a key) that YAML reads as one string over many lines.
std::string secrets_text() {
  std::string text;
  for (int k = 1; k <= 30; ++k) text += "TOKEN_" + std::to_string(k) + "=sk-live-" + std::to_string(1000 + k) + "\n";
  return text;
}

TEST_F(LearnConfigTest, AFileOfSecretsNamedAsSpaceFileOrAsTheConfigIsNotEchoedInTheError) {
  const auto secrets = write("secrets.env", secrets_text());
  const std::string rest = "learner: {name: policy_gradient}\ntrials_per_policy: 3\nbudget: {iterations: 2}\n";
  auto error_of = [&](const std::filesystem::path& file) {
    try {
      read_learn_config(file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (const std::filesystem::path& file :
       {write("c.yaml", "task: {name: q}\nspace_file: " + secrets.string() + "\n" + rest), secrets}) {
    const std::string e = error_of(file);
    ASSERT_FALSE(e.empty()) << file;
    // The message names the file and says what it is, and quotes no more than 80 characters.
    EXPECT_EQ(e.find(secrets.string() + ":1: expected "), 0u) << e;
    EXPECT_NE(e.find(" bytes, from line 1, column 1)"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_LT(e.size(), secrets.string().size() + 250) << e;
    for (int k = 7; k <= 30; ++k) {
      EXPECT_EQ(e.find("sk-live-" + std::to_string(1000 + k)), std::string::npos) << k << ": " << e;
    }
  }
}

TEST_F(LearnConfigTest, ALayerNameMustBeAPlainFolderName) {
  const std::string rest =
      "task: {name: noisy_quadratic, optimum: {x: 1}}\n"
      "space: [{name: x, initial: 0, increment: 1, lower: -5, upper: 5}]\n"
      "learner: {name: policy_gradient}\ntrials_per_policy: 3\nbudget: {iterations: 2}\n";
  for (const char* name :
       {"'../../x'", "'a/b'", "''", "'..'", "\"x\\x01\"", "'<b>x</b>'", "'a b'"}) {
    try {
      read_learn_config(write("c.yaml", std::string("layer: ") + name + "\n" + rest));
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(":1: key 'layer': expected a layer name of letters, "
                                           "digits, '_', '-' or '.' (a folder name), found "),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(read_learn_config(write("c.yaml", "layer: gait_A-2.v1\n" + rest)).layer, "gait_A-2.v1");
}

}  // namespace
}  // namespace laylearn
