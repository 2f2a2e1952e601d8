// Overlapping layered learning: an upper layer that re-opens parameters of a lower layer's frozen
// result (`reopen:`, docs/layered-learning.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/sha256.hpp"
#include "layered/stack.hpp"
#include "tasks/task_registry.hpp"
#include "run_fixture.hpp"
#include "stack_fixture.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

std::string reopening_experiment() { return testing::reopening_experiment(); }
std::string reopening_experiment(const std::string& reopen) {
  return testing::reopening_experiment(0, reopen);
}

class StackReopen : public testing::TempDirTest {
 protected:
  std::string run(const std::string& config, const std::string& out, bool resume = false) {
    std::ostringstream progress;
    run_stack(
        {.config = dir_ / config, .out = dir_ / out, .seed = {}, .robots = {}, .resume = resume},
        progress);
    return progress.str();
  }
  std::string error_of(const std::string& experiment, const std::string& out = "out",
                       bool resume = false) {
    const auto file = write("bad.yaml", experiment);
    try {
      std::ostringstream progress;
      run_stack({.config = file, .out = dir_ / out, .seed = {}, .robots = {}, .resume = resume},
                progress);
    } catch (const InputError& e) {
      if (!resume) {
        EXPECT_FALSE(fs::exists(dir_ / out)) << "a refused experiment left a directory";
      }
      return e.what();
    }
    return "(no error)";
  }
  ConfigNode policy(const fs::path& file) {
    return ConfigNode::load_file(file.string()).at("policy");
  }
};

TEST_F(StackReopen, TheUpperLayerLearnsTheReopenedParametersAndFreezesTheRefinedLowerResult) {
  write("e.yaml", reopening_experiment());
  const std::string progress = run("e.yaml", "out");
  EXPECT_NE(progress.find("re-opening {a, b} of layer 'base'"), std::string::npos) << progress;
  const fs::path layer = dir_ / "out/layers/top";
  // The layer's run searched the joint space: its own x, y, then base's a and b, starting from
  // base's learned values, with a's increment and bounds from base's space and b's as given.
  const ConfigNode config = ConfigNode::load_file((layer / "config.yaml").string());
  const ConfigNode base = policy(dir_ / "out/layers/base/result.yaml");
  const auto space = config.at("space").items();
  ASSERT_EQ(space.size(), 4u);
  EXPECT_EQ(space[2].at("name").as_string(), "lower.a");
  EXPECT_EQ(space[2].at("initial").as_double(), base.at("a").as_double());
  EXPECT_EQ(space[2].at("increment").as_double(), 0.5);
  EXPECT_EQ(space[2].at("unit").as_string(), "mm");
  EXPECT_EQ(space[3].at("name").as_string(), "lower.b");
  EXPECT_EQ(space[3].at("increment").as_double(), 0.25);
  EXPECT_EQ(space[3].at("upper").as_double(), 5.0);
  EXPECT_EQ(config.at("task").at("reopen").at("lower").items().size(), 2u);

  // The joint result splits into the layer's own part and base's refined result, both frozen.
  const ConfigNode joint = policy(layer / "result.yaml");
  const ConfigNode own = policy(layer / "parts/top.yaml");
  const ConfigNode refined = policy(layer / "parts/base.yaml");
  EXPECT_EQ(own.keys(), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(own.at("x").as_double(), joint.at("x").as_double());
  EXPECT_EQ(own.at("y").as_double(), joint.at("y").as_double());
  EXPECT_EQ(refined.keys(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(refined.at("a").as_double(), joint.at("lower.a").as_double());
  EXPECT_EQ(refined.at("b").as_double(), joint.at("lower.b").as_double());
  // The learning moved them (a run that ignored them would leave base's values).
  EXPECT_NE(refined.at("a").as_double(), base.at("a").as_double());
  const ConfigNode part = ConfigNode::load_file((layer / "parts/base.yaml").string());
  EXPECT_EQ(part.at("refined_by").as_string(), "top");
  // The refined lower result measured in the lower layer's task on the trials of its final
  // evaluation (seed S/base/final, its 20 trials), beside the score of its own result.
  const auto base_task = make_task(
      ConfigNode::parse("{name: noisy_quadratic, optimum: {a: 3, b: -2}, noise_sd: 0.5, "
                        "trial_wall_ms: 0}",
                        "base.yaml"),
      ParameterSpace({{"a", "mm", 0, 0.5, -10, 10}, {"b", "mm", 0, 0.5, -10, 10}}), dir_);
  const auto trials = base_task->make_worker()->evaluate(
      Eigen::Vector2d(refined.at("a").as_double(), refined.at("b").as_double()), 20,
      Seed(5).child("base").child("final"), nullptr);
  EXPECT_EQ(part.at("score").as_double(), base_task->aggregate(trials));
  EXPECT_EQ(part.at("trials").as_int(), 20);
  EXPECT_EQ(part.at("score_of_the_original").as_double(),
            ConfigNode::load_file((dir_ / "out/layers/base/result.yaml").string())
                .at("score")
                .as_double());
  const std::string part_trials = read(layer / "parts/base-trials.jsonl");
  EXPECT_EQ(std::count(part_trials.begin(), part_trials.end(), '\n'), 20);

  const auto m = nlohmann::json::parse(read(dir_ / "out/manifest.json"));
  const auto& parts = m["layers"][1]["parts"];
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0]["layer"], "top");
  EXPECT_EQ(parts[1]["layer"], "base");
  EXPECT_EQ(parts[1]["result"], "layers/top/parts/base.yaml");
  EXPECT_EQ(parts[1]["result_sha256"], sha256_file(layer / "parts/base.yaml"));
  EXPECT_FALSE(m["layers"][0].contains("parts"));
  // The original lower result stays as it was frozen.
  EXPECT_EQ(m["layers"][0]["result_sha256"], sha256_file(dir_ / "out/layers/base/result.yaml"));
  EXPECT_EQ(fs::status(layer / "parts/base.yaml").permissions() & fs::perms::owner_write,
            fs::perms::none);

  // experiment.yaml is itself an experiment that gives the same run.
  const std::string saved = read(dir_ / "out/experiment.yaml");
  EXPECT_NE(saved.find("{name: b, increment: 0.25, lower: -5, upper: 5}"), std::string::npos)
      << saved;
  EXPECT_NE(saved.find("{name: a, increment: 0.5, lower: -10, upper: 10}"), std::string::npos);
  write("again.yaml", saved);
  run("again.yaml", "again");
  for (const char* f : {"result.yaml", "parts/top.yaml", "parts/base.yaml", "iterations.jsonl"}) {
    EXPECT_EQ(read(dir_ / "again/layers/top" / f), read(layer / f)) << f;
  }
}

TEST_F(StackReopen, AResumeWritesMissingPartsAgainAndRefusesChangedOnes) {
  write("e.yaml", reopening_experiment());
  run("e.yaml", "out");
  const fs::path part = dir_ / "out/layers/top/parts/base.yaml";
  const std::string frozen = read(part);
  // Stopped after the result, before the parts and the manifest recorded them.
  auto m = nlohmann::json::parse(read(dir_ / "out/manifest.json"));
  m["layers"][1]["status"] = "running";
  m["layers"][1]["result_sha256"] = nullptr;
  for (auto& p : m["layers"][1]["parts"]) p["result_sha256"] = nullptr;
  fs::remove_all(dir_ / "out/layers/top/parts");
  write("out/manifest.json", m.dump(2) + "\n");
  run("e.yaml", "out", true);
  EXPECT_EQ(read(part), frozen);
  // A changed part of a finished layer is refused.
  fs::permissions(part, fs::perms::owner_write, fs::perm_options::add);
  write("out/layers/top/parts/base.yaml", frozen + "# edited\n");
  const std::string error = error_of(reopening_experiment(), "out", true);
  EXPECT_NE(error.find("the frozen part 'base' of layer 'top'"), std::string::npos) << error;
}

TEST_F(StackReopen, RefusesBadReopensBeforeAnyWork) {
  const auto refused = [&](const std::string& reopen, const std::string& expected) {
    const std::string error = error_of(reopening_experiment(reopen));
    EXPECT_NE(error.find(expected), std::string::npos) << error;
  };
  refused("    reopen:\n      - {layer: top, parameters: [x]}\n",
          "expected a layer this layer uses");
  refused("    reopen:\n      - {layer: base, parameters: [c]}\n",
          "expected a parameter of layer 'base' {a, b}");
  refused("    reopen:\n      - {layer: base, parameters: [a, a]}\n",
          "re-opened twice by this layer");
  refused("    reopen:\n      - {layer: base, parameters: []}\n",
          "a list of one or more parameters of layer 'base'");
  refused("    reopen:\n      - {layer: base, parameters: [{name: a, lower: -20}]}\n",
          "inside layer 'base''s [-10, 10]");
  refused("    reopen:\n      - {layer: base, parameters: [{name: a, increment: 0}]}\n",
          "a number above 0");
  refused("    reopen:\n      - {layer: base, parameters: [{name: a, colour: 1}]}\n", "colour");
  refused("    reopen:\n      - {layer: base, parameters: [a]}\n      - {layer: base, "
          "parameters: [b]}\n",
          "one entry per lower layer");
  refused("    reopen: {layer: base}\n", "a list of {layer: NAME, parameters: [...]}");
  // Re-opening is the layer's key, not the task's.
  const std::string in_task = testing::two_layer_experiment();
  const std::string task = "shift: {x: a, y: b},";
  std::string e = in_task;
  e.insert(e.find(task) + task.size(), " reopen: {lower: [a]},");
  const std::string error = error_of(e);
  EXPECT_NE(error.find("no task.reopen in a stack"), std::string::npos) << error;
}

// configs/overlapping-quadratic.yaml: the upper task also prefers the lower parameters at (0, 0),
// so with the lower layer frozen at about (3, -2) the best it can do is about -13, while the layer
// that re-opens them can reach 0. Scored without noise from the learned policies.
TEST_F(StackReopen, OnABenchmarkNeedingTheLowerMovedReopeningReachesTheOptimumSequentialCannot) {
  std::ostringstream progress;
  const fs::path out = dir_ / "oq";
  run_stack({.config = fs::path(LAYLEARN_SOURCE_DIR) / "configs/overlapping-quadratic.yaml",
             .out = out,
             .seed = {},
             .robots = {},
             .resume = false},
            progress);
  const auto value = [](double x, double y, double a, double b) {
    return -((x - (1 + a)) * (x - (1 + a)) + (y - b) * (y - b) + a * a + b * b);
  };
  const ConfigNode bottom = policy(out / "layers/bottom/result.yaml");
  const ConfigNode top = policy(out / "layers/top/result.yaml");
  const ConfigNode reopened = policy(out / "layers/top_reopened/result.yaml");
  const double sequential = value(top.at("x").as_double(), top.at("y").as_double(),
                                  bottom.at("a").as_double(), bottom.at("b").as_double());
  const double overlapping =
      value(reopened.at("x").as_double(), reopened.at("y").as_double(),
            reopened.at("lower.a").as_double(), reopened.at("lower.b").as_double());
  // The sequential layer's ceiling is -(a^2 + b^2) of the frozen lower policy.
  const double ceiling = -(bottom.at("a").as_double() * bottom.at("a").as_double() +
                           bottom.at("b").as_double() * bottom.at("b").as_double());
  EXPECT_LE(sequential, ceiling);
  EXPECT_LT(ceiling, -5.0);
  EXPECT_GT(overlapping, -3.0);
  EXPECT_GT(overlapping, ceiling + 5.0);
}

TEST_F(StackReopen, ALowerParameterIsReopenedByOneLayerOnly) {
  std::string e = reopening_experiment("    reopen:\n      - {layer: base, parameters: [a]}\n");
  e += R"(  - name: side
    uses: [base]
    reopen:
      - {layer: base, parameters: [a]}
    task: {name: shifted_quadratic, shift: {x: a}}
    space:
      - {name: x, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient}
    trials_per_policy: 1
    budget: {iterations: 1}
    final_trials: 1
)";
  const std::string error = error_of(e);
  EXPECT_NE(error.find("'a', re-opened by layer 'top' too"), std::string::npos) << error;
}

}  // namespace
}  // namespace laylearn
