// Overlapping layered learning, previous learned layer refinement: a layer that re-optimises a
// lower layer's parameters in an upper layer's task, the upper layer's learned policy held
// (`refine:`, docs/layered-learning.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/sha256.hpp"
#include "layered/stack.hpp"
#include "run_fixture.hpp"
#include "stack_fixture.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

const std::string kRefineLayer = testing::refine_layer();

std::string refining_experiment() { return testing::refining_experiment(); }

class StackRefine : public testing::TempDirTest {
 protected:
  std::string run(const std::string& experiment, const std::string& out, bool resume = false,
                  bool relearn = false) {
    write("e.yaml", experiment);
    std::ostringstream progress;
    run_stack({.config = dir_ / "e.yaml",
               .out = dir_ / out,
               .seed = {},
               .robots = {},
               .resume = resume,
               .backend = {},
               .relearn_stale = relearn},
              progress);
    return progress.str();
  }
  std::string error_of(const std::string& experiment) {
    try {
      run(experiment, "refused");
    } catch (const InputError& e) {
      EXPECT_FALSE(fs::exists(dir_ / "refused")) << "a refused experiment left a directory";
      return e.what();
    }
    return "(no error)";
  }
  ConfigNode policy(const fs::path& file) {
    return ConfigNode::load_file(file.string()).at("policy");
  }
};

TEST_F(StackRefine, ARefineLayerLearnsOnlyTheLowerParametersWithTheUpperPolicyHeld) {
  const std::string progress = run(refining_experiment(), "out");
  EXPECT_NE(progress.find("refining {a, b} of layer 'base' in layer 'top''s task, its policy held"),
            std::string::npos)
      << progress;
  const fs::path layer = dir_ / "out/layers/base_refined";
  const ConfigNode base = policy(dir_ / "out/layers/base/result.yaml");
  const ConfigNode top = policy(dir_ / "out/layers/top/result.yaml");
  // Its run searched base's a and b only, from base's learned values, b with its own increment,
  // in top's task holding top's result.
  const ConfigNode config = ConfigNode::load_file((layer / "config.yaml").string());
  const auto space = config.at("space").items();
  ASSERT_EQ(space.size(), 2u);
  EXPECT_EQ(space[0].at("name").as_string(), "lower.a");
  EXPECT_EQ(space[0].at("initial").as_double(), base.at("a").as_double());
  EXPECT_EQ(space[0].at("increment").as_double(), 0.5);
  EXPECT_EQ(space[1].at("increment").as_double(), 0.25);
  EXPECT_EQ(config.at("task").at("name").as_string(), "shifted_quadratic");
  EXPECT_EQ(fs::path(config.at("task").at("hold").as_string()),
            dir_ / "out/layers/top/result.yaml");

  // Its parts: top's policy as it was held, and base refined (the joint policy's a and b).
  const ConfigNode joint = policy(layer / "result.yaml");
  const ConfigNode held = policy(layer / "parts/base_refined.yaml");
  EXPECT_EQ(held.keys(), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(held.at("x").as_double(), top.at("x").as_double());
  EXPECT_EQ(held.at("y").as_double(), top.at("y").as_double());
  const ConfigNode refined = policy(layer / "parts/base.yaml");
  EXPECT_EQ(refined.at("a").as_double(), joint.at("lower.a").as_double());
  EXPECT_EQ(refined.at("b").as_double(), joint.at("lower.b").as_double());
  EXPECT_NE(refined.at("a").as_double(), base.at("a").as_double());
  EXPECT_EQ(
      ConfigNode::load_file((layer / "parts/base.yaml").string()).at("refined_by").as_string(),
      "base_refined");

  // A layer that uses the refine layer is handed the refined base result.
  const ConfigNode above =
      ConfigNode::load_file((dir_ / "out/layers/top_again/config.yaml").string());
  EXPECT_EQ(fs::path(above.at("task").at("lower").as_string()), layer / "parts/base.yaml");

  const auto m = nlohmann::json::parse(read(dir_ / "out/manifest.json"));
  const auto& entry = m["layers"][2];
  EXPECT_EQ(entry["name"], "base_refined");
  ASSERT_EQ(entry["parts"].size(), 2u);
  EXPECT_EQ(entry["parts"][1]["result_sha256"], sha256_file(layer / "parts/base.yaml"));

  // experiment.yaml is itself an experiment that gives the same run.
  const std::string saved = read(dir_ / "out/experiment.yaml");
  EXPECT_NE(saved.find("refine:"), std::string::npos) << saved;
  run(saved, "again");
  for (const char* f :
       {"result.yaml", "parts/base.yaml", "parts/base_refined.yaml", "iterations.jsonl"}) {
    EXPECT_EQ(read(dir_ / "again/layers/base_refined" / f), read(layer / f)) << f;
  }
  EXPECT_EQ(read(dir_ / "again/layers/top_again/result.yaml"),
            read(dir_ / "out/layers/top_again/result.yaml"));
}

TEST_F(StackRefine, RefusesBadRefinementsBeforeAnyWork) {
  const auto refused = [&](const std::string& refine, const std::string& expected) {
    const std::string layer = "  - name: base_refined\n    refine: " + refine +
                              "\n    learner: {name: policy_gradient}\n"
                              "    trials_per_policy: 1\n    budget: {iterations: 1}\n";
    const std::string error = error_of(testing::two_layer_experiment() + layer);
    EXPECT_NE(error.find(expected), std::string::npos) << refine << "\n" << error;
  };
  refused("{layer: base, in: nowhere, parameters: [a]}", "the name of a layer of this file");
  refused("{layer: base, in: base_refined, parameters: [a]}", "expected another layer");
  refused("{layer: top, in: base, parameters: [x]}", "a layer that layer 'base' uses");
  refused("{layer: base, in: top, parameters: [c]}", "a parameter of layer 'base' {a, b}");
  refused("{layer: base, in: top, parameters: [a, a]}", "refined twice by this layer");
  refused("{layer: base, in: top, parameters: [{name: a, upper: 20}]}",
          "inside layer 'base''s [-10, 10]");
  refused("{layer: base, in: top}", "parameters");
  // Its task and space are the layers' it names.
  std::string with_task = kRefineLayer;
  with_task.insert(with_task.find("    learner"), "    task: {name: noisy_quadratic}\n");
  EXPECT_NE(error_of(testing::two_layer_experiment() + with_task)
                .find("no 'task' in a refine or seam layer"),
            std::string::npos);
  // The upper layer must hold a policy of its own parameters alone.
  std::string reopening = testing::reopening_experiment() + kRefineLayer;
  EXPECT_NE(error_of(reopening).find("a layer that learns its own parameters only"),
            std::string::npos);
  // Two refinements of one parameter are two results, each in its own layer's parts.
  std::string twice = kRefineLayer;
  twice.replace(twice.find("base_refined"), 12, "second_refine");
  EXPECT_EQ(error_of(refining_experiment() + twice), "(no error)");
}

// A changed upper layer makes the refinement (which holds its policy) and every layer above it
// stale; the re-learned ones end as a fresh run of the new experiment.
TEST_F(StackRefine, AChangedUpperLayerMakesTheRefinementStale) {
  run(refining_experiment(), "out");
  std::string changed = refining_experiment();
  const std::size_t top = changed.find("final_trials: 20", changed.find("name: top"));
  changed.replace(top, 16, "final_trials: 21");
  const std::string progress = run(changed, "out", true, true);
  EXPECT_NE(progress.find("'base_refined' (it uses layer 'top', which is stale)"),
            std::string::npos)
      << progress;
  run(changed, "fresh");
  for (const char* f :
       {"layers/base/result.yaml", "layers/top/result.yaml", "layers/base_refined/result.yaml",
        "layers/base_refined/parts/base.yaml", "layers/top_again/result.yaml"}) {
    EXPECT_EQ(read(dir_ / "out" / f), read(dir_ / "fresh" / f)) << f;
  }
}

// configs/overlapping-quadratic.yaml's refinement: with top's (x, y) held, the upper task's
// noise-free value is -((x - 1 - a)^2 + (y - b)^2 + a^2 + b^2), whose best over (a, b) is
// -((x - 1)^2 + y^2) / 2 at ((x - 1) / 2, y / 2): refinement alone stops there, above the
// sequential top; the layer learned again on the refined base gains more.
TEST_F(StackRefine, OnTheOverlappingBenchmarkRefinementReachesItsKnownCeiling) {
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
  const ConfigNode refined = policy(out / "layers/bottom_refined/parts/bottom.yaml");
  const ConfigNode again = policy(out / "layers/top_on_refined/result.yaml");
  const double x = top.at("x").as_double(), y = top.at("y").as_double();
  const double sequential = value(x, y, bottom.at("a").as_double(), bottom.at("b").as_double());
  const double refinement = value(x, y, refined.at("a").as_double(), refined.at("b").as_double());
  const double ceiling = -((x - 1) * (x - 1) + y * y) / 2;
  EXPECT_LE(refinement, ceiling + 1e-12);
  EXPECT_GT(refinement, ceiling - 1.5);
  EXPECT_GT(refinement, sequential + 2.0);
  const double relearned = value(again.at("x").as_double(), again.at("y").as_double(),
                                 refined.at("a").as_double(), refined.at("b").as_double());
  EXPECT_GT(relearned, refinement);

  // The seam: top_alone learned on (a, b) = (0, 0), joined with the bottom layer by learning
  // only a and x; with b and y held its best is -((y - b)^2 + b^2), at a = 0, x = 1. Handing
  // top_alone the bottom layer without learning the seam is far worse.
  const ConfigNode alone = policy(out / "layers/top_alone/result.yaml");
  const ConfigNode joined = policy(out / "layers/joined/parts/joined.yaml");
  const ConfigNode joined_bottom = policy(out / "layers/joined/parts/bottom.yaml");
  const double b = bottom.at("b").as_double(), y_held = alone.at("y").as_double();
  EXPECT_EQ(joined.at("y").as_double(), y_held);
  EXPECT_EQ(joined_bottom.at("b").as_double(), b);
  const double plugged = value(alone.at("x").as_double(), y_held, bottom.at("a").as_double(), b);
  const double seam =
      value(joined.at("x").as_double(), y_held, joined_bottom.at("a").as_double(), b);
  const double seam_ceiling = -((y_held - b) * (y_held - b) + b * b);
  EXPECT_LE(seam, seam_ceiling + 1e-12);
  EXPECT_GT(seam, seam_ceiling - 1.5);
  EXPECT_GT(seam, plugged + 5.0);

  // Concurrent: a and b from the bottom layer's initial policy, learned with x and y, scored in
  // the upper task plus (weight 1) the bottom layer's own task: the best of the sum is -6.5, at
  // (a, b) = (1.5, -1), between the two tasks' optima (0, 0) and (3, -2).
  const ConfigNode c = policy(out / "layers/top_concurrent/result.yaml");
  const double ca = c.at("lower.a").as_double(), cb = c.at("lower.b").as_double();
  const double sum = value(c.at("x").as_double(), c.at("y").as_double(), ca, cb) -
                     ((ca - 3) * (ca - 3) + (cb + 2) * (cb + 2));
  EXPECT_LE(sum, -6.5 + 1e-12);
  EXPECT_GT(sum, -6.5 - 2.0);
  EXPECT_GT(ca, 0.5);
  EXPECT_LT(ca, 2.5);
  EXPECT_LT(cb, -0.25);
  EXPECT_GT(cb, -1.75);
}

TEST_F(StackRefine, RefusesBadConcurrentLayersBeforeAnyWork) {
  const auto refused = [&](const std::string& concurrent, const std::string& expected) {
    std::string e = testing::two_layer_experiment();
    e.insert(e.find("    uses: [base]\n") + 17, concurrent);
    const std::string error = error_of(e);
    EXPECT_NE(error.find(expected), std::string::npos) << concurrent << "\n" << error;
  };
  refused("    concurrent: {layer: top, every: 1, weight: 1}\n", "a layer this layer uses");
  refused("    concurrent: {layer: base, every: 0, weight: 1}\n", "a whole number from 1");
  refused("    concurrent: {layer: base, every: 1, weight: -2}\n", "a number >= 0");
  refused("    concurrent: {layer: base, every: 1, weight: 1, from: scratch}\n",
          "expected learned or initial");
  refused("    concurrent: {layer: base, every: 1, weight: 1, parameters: [c]}\n",
          "a parameter of layer 'base' {a, b}");
  refused(
      "    concurrent: {layer: base, every: 1, weight: 1}\n    reopen: [{layer: base, "
      "parameters: [a]}]\n",
      "reopen: or concurrent:, not both");
}

// A seam layer's own learned parameters start from the held layer's learned values and end in
// its part with the held ones; the saved experiment gives the same run.
TEST_F(StackRefine, ASeamLearnsTheNamedParametersOfBothLayersAndHoldsTheRest) {
  const std::string e = testing::seam_experiment();
  const std::string progress = run(e, "out");
  EXPECT_NE(progress.find("joining layer 'base' to layer 'top''s task at the seam: learning {b} of "
                          "'base' and {x} of 'top', the rest held"),
            std::string::npos)
      << progress;
  const fs::path layer = dir_ / "out/layers/joined";
  const ConfigNode top = policy(dir_ / "out/layers/top/result.yaml");
  const ConfigNode base = policy(dir_ / "out/layers/base/result.yaml");
  const ConfigNode config = ConfigNode::load_file((layer / "config.yaml").string());
  const auto space = config.at("space").items();
  ASSERT_EQ(space.size(), 2u);
  EXPECT_EQ(space[0].at("name").as_string(), "x");
  EXPECT_EQ(space[0].at("initial").as_double(), top.at("x").as_double());
  EXPECT_EQ(space[0].at("increment").as_double(), 0.25);
  EXPECT_EQ(space[1].at("name").as_string(), "lower.b");
  EXPECT_EQ(space[1].at("initial").as_double(), base.at("b").as_double());
  // The base result replaces the lower policy top was learned on.
  EXPECT_EQ(fs::path(config.at("task").at("lower").as_string()),
            dir_ / "out/layers/base/result.yaml");
  const ConfigNode joint = policy(layer / "result.yaml");
  const ConfigNode own = policy(layer / "parts/joined.yaml");
  EXPECT_EQ(own.at("x").as_double(), joint.at("x").as_double());
  EXPECT_EQ(own.at("y").as_double(), top.at("y").as_double());
  const ConfigNode lower = policy(layer / "parts/base.yaml");
  EXPECT_EQ(lower.at("a").as_double(), base.at("a").as_double());
  EXPECT_EQ(lower.at("b").as_double(), joint.at("lower.b").as_double());
  const std::string saved = read(dir_ / "out/experiment.yaml");
  run(saved, "again");
  for (const char* f : {"result.yaml", "parts/base.yaml", "parts/joined.yaml"}) {
    EXPECT_EQ(read(dir_ / "again/layers/joined" / f), read(layer / f)) << f;
  }
  // Refused: an own parameter the held layer lacks, a setting its task does not take.
  std::string bad = e;
  bad.replace(bad.find("own: [{name: x, increment: 0.25}]"), 33, "own: [z]");
  EXPECT_NE(error_of(bad).find("a parameter of layer 'top' {x, y}"), std::string::npos)
      << error_of(bad);
  bad = e;
  bad.replace(bad.find("parameters: [b],"), 16, "as: gait, parameters: [b],");
  EXPECT_NE(error_of(bad).find("one of {lower}"), std::string::npos) << error_of(bad);
}

}  // namespace
}  // namespace laylearn
