#include "tasks/shifted_quadratic.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <fstream>

#include "core/errors.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

const ParameterSpace kSpace({{"x", "mm", 0, 1, -10, 10}, {"y", "deg", 0, 1, -10, 10}});

class ShiftedQuadraticTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("laylearn-shifted-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "lower.yaml") << "policy:\n  a: 2.5\n  b: -4\nscore: 0.5\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::unique_ptr<Task> task(const std::string& yaml) {
    return make_task(ConfigNode::parse(yaml, "t.yaml"), kSpace, dir_);
  }
  std::string error_of(const std::string& yaml) {
    try {
      task(yaml);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(ShiftedQuadraticTest, TheOptimumIsTheOffsetPlusTheLowerPolicysValues) {
  const auto t =
      task("{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b}}");
  const auto& q = dynamic_cast<const ShiftedQuadratic&>(*t);
  EXPECT_EQ(q.optimum(), Eigen::Vector2d(3.5, -4));
  // Without noise each trial is minus the squared distance to it: (0-3.5)^2 + (0+4)^2.
  const auto trials = t->make_worker()->evaluate(Eigen::Vector2d(0, 0), 2, Seed(1), nullptr);
  EXPECT_EQ(trials[0].value, -(3.5 * 3.5 + 16));
  EXPECT_EQ(t->name(), "shifted_quadratic");
  // An unshifted parameter keeps its offset (0 by default).
  const auto only_x = task("{name: shifted_quadratic, lower: lower.yaml, shift: {x: b}}");
  EXPECT_EQ(dynamic_cast<const ShiftedQuadratic&>(*only_x).optimum(), Eigen::Vector2d(-4, 0));
}

TEST_F(ShiftedQuadraticTest, APreferenceOnTheLowerPolicyCostsEveryTrialItsSquaredDistance) {
  // lower (2.5, -4), prefer a: 1, b: -4: a penalty of 1.5^2 + 0 = 2.25 on top of the quadratic.
  const auto t = task("{name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, "
                      "shift: {x: a, y: b}, prefer: {a: 1, b: -4}}");
  EXPECT_EQ(dynamic_cast<const ShiftedQuadratic&>(*t).penalty(), 2.25);
  const auto at_optimum = t->make_worker()->evaluate(Eigen::Vector2d(3.5, -4), 1, Seed(1), nullptr);
  EXPECT_EQ(at_optimum[0].value, -2.25);
  EXPECT_NE(error_of("{name: shifted_quadratic, lower: lower.yaml, shift: {x: a}, prefer: {c: 1}}")
                .find("key 'prefer.c': expected a target for a parameter of the lower policy {a, b}"),
            std::string::npos);
}

TEST_F(ShiftedQuadraticTest, TheLowerPolicyMayBeWrittenInline) {
  const auto t = task("{name: shifted_quadratic, lower: {a: 2.5, b: -4}, offset: {x: 1}, "
                      "shift: {x: a, y: b}}");
  EXPECT_EQ(dynamic_cast<const ShiftedQuadratic&>(*t).optimum(), Eigen::Vector2d(3.5, -4));
  EXPECT_NE(error_of("{name: shifted_quadratic, lower: {b: 1}, shift: {x: a}}")
                .find("a parameter of the lower policy {b} (inline)"),
            std::string::npos);
}

TEST_F(ShiftedQuadraticTest, DeclaresTheLowerResultItTakes) {
  ASSERT_EQ(task_inputs("shifted_quadratic").size(), 1u);
  EXPECT_EQ(task_inputs("shifted_quadratic")[0].setting, "lower");
  EXPECT_TRUE(task_inputs("noisy_quadratic").empty());
  EXPECT_TRUE(task_inputs("bernoulli").empty());
  EXPECT_TRUE(is_task("shifted_quadratic"));
  EXPECT_FALSE(is_task("shifted"));
  EXPECT_THROW(task_inputs("shifted"), std::invalid_argument);
}

TEST_F(ShiftedQuadraticTest, RefusesBadSettingsNamingTheKey) {
  EXPECT_NE(error_of("{name: shifted_quadratic, lower: lower.yaml, shift: {x: c}}")
                .find("key 'shift.x': expected a parameter of the lower policy {a, b}"),
            std::string::npos);
  EXPECT_NE(error_of("{name: shifted_quadratic, shift: {x: a}}").find("lower"), std::string::npos);
  EXPECT_NE(error_of("{name: shifted_quadratic, lower: none.yaml, shift: {x: a}}")
                .find("none.yaml', which does not exist"),
            std::string::npos);
  EXPECT_NE(error_of("{name: shifted_quadratic, lower: lower.yaml, shift: {z: a}}").find("shift"),
            std::string::npos);
  EXPECT_NE(
      error_of("{name: shifted_quadratic, lower: lower.yaml, shift: {}}").find("an empty map"),
      std::string::npos);
}

// In a forked child (a death test), so the registration does not reach the other tests' lists.
TEST(TaskRegistryDeathTest, ATaskRegisteredFromOutsideIsBuiltByNameWithItsInputs) {
  EXPECT_EXIT(
      {
        register_task(
            "my_quadratic",
            [](const ConfigNode&, const ParameterSpace& space, const fs::path& dir) {
              const ConfigNode inner =
                  ConfigNode::parse("{name: noisy_quadratic, optimum: {x: 1, y: 2}}", "i.yaml");
              return make_task(inner, space, dir);
            },
            {{"lower", "unused"}});
        const auto t = make_task(ConfigNode::parse("{name: my_quadratic}", "t.yaml"), kSpace, ".");
        bool refused = false;
        try {
          register_task("noisy_quadratic", &make_shifted_quadratic);
        } catch (const std::invalid_argument&) {
          refused = true;
        }
        const bool ok = t->name() == "noisy_quadratic" && refused && is_task("my_quadratic") &&
                        task_names().back() == "my_quadratic" &&
                        task_inputs("my_quadratic").size() == 1;
        std::exit(ok ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace laylearn
