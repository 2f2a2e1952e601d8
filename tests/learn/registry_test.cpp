#include "learn/registry.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "core/errors.hpp"

namespace laylearn {
namespace {

const ParameterSpace kSpace({{"a", "mm", 10, 1, 0, 100}});

std::string error_of(const std::string& yaml) {
  try {
    make_learner(ConfigNode::parse(yaml, "c.yaml"), kSpace, Seed(1));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LearnerRegistry, BuildsThePolicyGradientWithThePapersDefaults) {
  auto l = make_learner(ConfigNode::parse("{name: policy_gradient}", "c.yaml"), kSpace, Seed(1));
  EXPECT_EQ(l->name(), "policy_gradient");
  EXPECT_EQ(l->settings(), (nlohmann::json{{"policies_per_iteration", 8},
                                           {"step_size", 2.0},
                                           {"include_base", true},
                                           {"step_convention", "per_increment"}}));
  EXPECT_EQ(l->ask().size(), 8u);
  EXPECT_EQ(learner_names(), (std::vector<std::string>{"policy_gradient", "hill_climb", "nelder_mead", "genetic", "cmaes", "bayes_opt", "random_search"}));
}

TEST(LearnerRegistry, ReadsEverySetting) {
  auto l = make_learner(
      ConfigNode::parse("{name: policy_gradient, policies_per_iteration: 15, step_size: 0.5, "
                        "include_base: false, step_convention: unit}",
                        "c.yaml"),
      kSpace, Seed(1));
  EXPECT_EQ(l->settings(), (nlohmann::json{{"policies_per_iteration", 15},
                                           {"step_size", 0.5},
                                           {"include_base", false},
                                           {"step_convention", "unit"}}));
}

TEST(LearnerRegistry, RefusesBadSettingsNamingKeyAndValue) {
  EXPECT_EQ(
      error_of("{name: simplex}"),
      "c.yaml:1: key 'name': expected one of the learners {policy_gradient, hill_climb, nelder_mead, genetic, cmaes, bayes_opt, random_search}, found 'simplex'");
  EXPECT_EQ(
      error_of("{name: policy_gradient, eta: 2}"),
      "c.yaml:1: key 'eta': expected one of the keys {name, policies_per_iteration, step_size, "
      "include_base, step_convention}, found the unknown key 'eta'");
  EXPECT_EQ(
      error_of("{name: policy_gradient, policies_per_iteration: 2}"),
      "c.yaml:1: key 'policies_per_iteration': expected a whole number from 3 to 100000 (the base "
      "and at least two perturbations), found '2'");
  EXPECT_EQ(error_of("{name: policy_gradient, step_size: 0}"),
            "c.yaml:1: key 'step_size': expected a number > 0, found '0'");
  EXPECT_EQ(error_of("{name: policy_gradient, step_size: .inf}"),
            "c.yaml:1: key 'step_size': expected a finite number, found '.inf'");
  EXPECT_EQ(error_of("{name: policy_gradient, step_convention: literal}"),
            "c.yaml:1: key 'step_convention': expected per_increment or unit, found 'literal'");
  EXPECT_EQ(error_of("{name: policy_gradient, include_base: maybe}"),
            "c.yaml:1: key 'include_base': expected true or false, found 'maybe'");
  EXPECT_EQ(error_of("{policies_per_iteration: 8}"),
            "c.yaml:1: key 'name': expected a value, found nothing (the key is missing)");
}

// In a forked child (a death test), so the registration does not reach the other tests' lists.
TEST(LearnerRegistryDeathTest, ALearnerRegisteredFromOutsideIsBuiltByNameAfterTheShippedOnes) {
  EXPECT_EXIT(
      {
        register_learner("my_gradient", [](const ConfigNode& node, const ParameterSpace& space,
                                           Seed seed) {
          node.check_keys({"name"});
          return make_learner(ConfigNode::parse("{name: policy_gradient}", "inner.yaml"), space,
                              seed);
        });
        const auto l =
            make_learner(ConfigNode::parse("{name: my_gradient}", "c.yaml"), kSpace, Seed(1));
        bool refused = false;
        try {
          register_learner("my_gradient", &make_policy_gradient);
        } catch (const std::invalid_argument&) {
          refused = true;
        }
        try {
          register_learner("", &make_policy_gradient);
          refused = false;
        } catch (const std::invalid_argument&) {
        }
        const bool ok = l->name() == "policy_gradient" && refused &&
                        learner_names().size() == 8 && learner_names().back() == "my_gradient";
        std::exit(ok ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace laylearn
