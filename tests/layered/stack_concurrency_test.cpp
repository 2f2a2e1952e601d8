// Layers that do not use one another learn at the same time on one pool of robots (run_stack):
// the results are those of learning them one after another, and a stack stopped with a layer
// finished above an unfinished one it does not use resumes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "layered/stack.hpp"
#include "run_fixture.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

// Two independent pairs: left_top uses left, right_top uses right. Listed bottoms first, so
// left_top (3rd) can finish while right (2nd) still learns.
std::string two_pairs(int trial_wall_ms) {
  const std::string ms = std::to_string(trial_wall_ms);
  const auto bottom = [&](const std::string& name, const std::string& a) {
    return "  - name: " + name +
           "\n    task: {name: noisy_quadratic, optimum: {a: " + a +
           ", b: -2}, noise_sd: 0.5, trial_wall_ms: " + ms +
           "}\n    space:\n"
           "      - {name: a, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}\n"
           "      - {name: b, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}\n"
           "    learner: {name: policy_gradient, policies_per_iteration: 6, include_base: true}\n"
           "    trials_per_policy: 2\n    budget: {iterations: 5}\n    final_trials: 10\n";
  };
  const auto top = [&](const std::string& name, const std::string& uses) {
    return "  - name: " + name + "\n    uses: [" + uses +
           "]\n    task: {name: shifted_quadratic, offset: {x: 1}, shift: {x: a, y: b}, "
           "noise_sd: 0.5, trial_wall_ms: " +
           ms +
           "}\n    space:\n"
           "      - {name: x, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}\n"
           "      - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}\n"
           "    learner: {name: hill_climb}\n"
           "    trials_per_policy: 2\n    budget: {iterations: 5}\n    final_trials: 10\n";
  };
  return "seed: 11\nrobots: 1\nlayers:\n" + bottom("left", "3") + bottom("right", "-4") +
         top("left_top", "left") + top("right_top", "right");
}

const char* const kLayers[] = {"left", "right", "left_top", "right_top"};

class StackConcurrency : public testing::TempDirTest {
 protected:
  std::string run(const std::string& out, int robots, bool resume = false) {
    std::ostringstream progress;
    run_stack({.config = dir_ / "pairs.yaml", .out = dir_ / out, .seed = {}, .robots = robots,
               .resume = resume},
              progress);
    return progress.str();
  }
  void expect_same_results(const std::string& a, const std::string& b) {
    for (const char* layer : kLayers) {
      const fs::path l = fs::path("layers") / layer;
      EXPECT_EQ(read(dir_ / a / l / "result.yaml"), read(dir_ / b / l / "result.yaml")) << layer;
      EXPECT_EQ(read(dir_ / a / l / "iterations.jsonl"), read(dir_ / b / l / "iterations.jsonl"))
          << layer;
    }
  }
};

TEST_F(StackConcurrency, IndependentLayersLearnAtOnceWithTheResultsOfLearningThemInTurn) {
  write("pairs.yaml", two_pairs(2));
  const std::string one = run("one", 1);
  const std::string two = run("two", 2);
  expect_same_results("one", "two");
  // One robot: the layers in turn, with the progress lines as they always were.
  EXPECT_LT(one.find("frozen: " + (dir_ / "one/layers/left/result.yaml").string()),
            one.find("layer 2/4 'right'"));
  EXPECT_EQ(one.find("[left]"), std::string::npos);
  // Two robots: 'right' starts before 'left' is frozen, and each layer's lines say whose they are.
  EXPECT_LT(two.find("layer 2/4 'right'"),
            two.find("frozen: " + (dir_ / "two/layers/left/result.yaml").string()));
  EXPECT_NE(two.find("[left] layer 1/4 'left', iteration 1/5"), std::string::npos) << two;
  EXPECT_NE(two.find("[right_top] layer 4/4 'right_top', iteration 5/5"), std::string::npos) << two;
  // The manifest is whole and records every layer frozen.
  const auto manifest = nlohmann::json::parse(read(dir_ / "two/manifest.json"));
  for (const auto& l : manifest.at("layers")) EXPECT_EQ(l.at("status"), "finished") << l;
}

TEST_F(StackConcurrency, ResumesWithALayerFinishedAboveAnUnfinishedOneItDoesNotUse) {
  write("pairs.yaml", two_pairs(0));
  run("whole", 2);
  run("cut", 2);
  // As if stopped while 'right' learned: left and left_top finished, right and right_top not.
  fs::remove_all(dir_ / "cut/layers/right");
  fs::remove_all(dir_ / "cut/layers/right_top");
  auto manifest = nlohmann::json::parse(read(dir_ / "cut/manifest.json"));
  for (auto& l : manifest.at("layers")) {
    if (l.at("name") == "right" || l.at("name") == "right_top") {
      l["status"] = "pending";
      l["result_sha256"] = nullptr;
    }
  }
  write("cut/manifest.json", manifest.dump(2) + "\n");
  const std::string resumed = run("cut", 2, true);
  EXPECT_NE(resumed.find("finished earlier"), std::string::npos) << resumed;
  expect_same_results("whole", "cut");
}

TEST_F(StackConcurrency, RefusesAFinishedLayerAboveAnUnfinishedOneItUses) {
  write("pairs.yaml", two_pairs(0));
  run("out", 2);
  auto manifest = nlohmann::json::parse(read(dir_ / "out/manifest.json"));
  for (auto& l : manifest.at("layers")) {
    if (l.at("name") == "left") l["status"] = "running";
  }
  write("out/manifest.json", manifest.dump(2) + "\n");
  try {
    run("out", 2, true);
    FAIL() << "a finished layer above an unfinished layer it uses was resumed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'left', which it uses"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace laylearn
