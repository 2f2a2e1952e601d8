// Stale layers: a resumed stack whose experiment changed re-learns the changed layers and every
// layer above them, keeps the others, and never mixes old and new (docs/layered-learning.md,
// "Stale layers").
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "core/errors.hpp"
#include "core/sha256.hpp"
#include "layered/stack.hpp"
#include "run_fixture.hpp"
#include "stack_fixture.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

// The two-layer stack with the n-th (0: base, 1: top) layer's final_trials 20 -> 21.
std::string changed_layer(int n) {
  std::string e = testing::two_layer_experiment();
  std::size_t at = e.find("final_trials: 20");
  if (n == 1) at = e.find("final_trials: 20", at + 1);
  e.replace(at, 16, "final_trials: 21");
  return e;
}

class StackStale : public testing::TempDirTest {
 protected:
  std::string run(const std::string& experiment, const std::string& out, bool resume,
                  bool relearn = true, std::optional<std::uint64_t> seed = {}) {
    write("e.yaml", experiment);
    std::ostringstream progress;
    run_stack({.config = dir_ / "e.yaml",
               .out = dir_ / out,
               .seed = seed,
               .robots = {},
               .resume = resume,
               .backend = {},
               .relearn_stale = relearn},
              progress);
    return progress.str();
  }
  std::string error_of(const std::string& experiment, const std::string& out, bool relearn) {
    try {
      run(experiment, out, true, relearn);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  nlohmann::json manifest(const std::string& out) {
    return nlohmann::json::parse(read(dir_ / out / "manifest.json"));
  }
  // The files of a layer a fresh run of `experiment` writes, to compare with a re-learned one.
  void expect_layer_as_fresh(const std::string& experiment, const std::string& layer,
                             const std::string& out) {
    run(experiment, "fresh-" + layer, false);
    // (trials.jsonl holds the same lines in the order robots finished them.)
    for (const char* f : {"iterations.jsonl", "result.yaml"}) {
      EXPECT_TRUE(read(dir_ / out / "layers" / layer / f) ==
                  read(dir_ / ("fresh-" + layer) / "layers" / layer / f))
          << layer << "/" << f;
    }
    EXPECT_EQ(manifest(out)["layers"], manifest("fresh-" + layer)["layers"]);
  }
};

TEST_F(StackStale, AChangedUpperLayerIsRelearnedAndTheLowerOneKept) {
  run(testing::two_layer_experiment(), "out", false);
  const std::string base = read(dir_ / "out/layers/base/result.yaml");
  const std::string old_top = read(dir_ / "out/layers/top/result.yaml");
  const auto before = manifest("out");
  // The manifest records what each result was made from.
  EXPECT_EQ(before["layers"][1]["inputs"][0]["layer"], "base");
  EXPECT_EQ(before["layers"][1]["inputs"][0]["result_sha256"], before["layers"][0]["result_sha256"]);
  EXPECT_EQ(before["layers"][0]["config_sha256"].get<std::string>().size(), 64u);

  const std::string progress = run(changed_layer(1), "out", true);
  EXPECT_NE(progress.find("stale: 'top' (its config changed at layers[1].final_trials)"),
            std::string::npos)
      << progress;
  EXPECT_NE(progress.find("finished earlier: frozen result"), std::string::npos) << progress;
  EXPECT_EQ(read(dir_ / "out/layers/base/result.yaml"), base);
  EXPECT_EQ(manifest("out")["layers"][0], before["layers"][0]);
  // The earlier run of the stale layer is kept aside, whole.
  EXPECT_EQ(read(dir_ / "out/stale/top-1/result.yaml"), old_top);
  EXPECT_TRUE(fs::exists(dir_ / "out/stale/top-1/iterations.jsonl"));
  // What it learned now is what a fresh run of the changed experiment learns.
  expect_layer_as_fresh(changed_layer(1), "top", "out");
  EXPECT_EQ(read(dir_ / "out/experiment.yaml"), read(dir_ / "fresh-top/experiment.yaml"));
  // Changed back: stale again, and its second earlier run goes beside the first.
  run(testing::two_layer_experiment(), "out", true);
  EXPECT_TRUE(fs::exists(dir_ / "out/stale/top-2/result.yaml"));
  EXPECT_EQ(read(dir_ / "out/layers/top/result.yaml"), old_top);
}

TEST_F(StackStale, AChangedLowerLayerMakesEveryLayerAboveItStale) {
  run(testing::two_layer_experiment(), "out", false);
  const std::string progress = run(changed_layer(0), "out", true);
  EXPECT_NE(progress.find("'base' (its config changed at layers[0].final_trials); 'top' (it uses "
                          "layer 'base', which is stale)"),
            std::string::npos)
      << progress;
  expect_layer_as_fresh(changed_layer(0), "base", "out");
  for (const char* f : {"iterations.jsonl", "result.yaml"}) {
    EXPECT_EQ(read(dir_ / "out/layers/top" / f), read(dir_ / "fresh-base/layers/top" / f)) << f;
  }
}

TEST_F(StackStale, ANewSeedMakesEveryLayerStale) {
  run(testing::two_layer_experiment(), "out", false);
  const std::string progress = run(testing::two_layer_experiment(), "out", true, true, 6);
  EXPECT_NE(progress.find("'base' (the experiment's seed changed)"), std::string::npos)
      << progress;
  EXPECT_TRUE(fs::exists(dir_ / "out/stale/base-1/result.yaml"));
  EXPECT_TRUE(fs::exists(dir_ / "out/stale/top-1/result.yaml"));
}

TEST_F(StackStale, WithoutRelearningAChangedExperimentIsRefusedAndNothingChanges) {
  run(testing::two_layer_experiment(), "out", false);
  const std::string manifest_before = read(dir_ / "out/manifest.json");
  const std::string experiment_before = read(dir_ / "out/experiment.yaml");
  const std::string error = error_of(changed_layer(0), "out", false);
  EXPECT_NE(error.find("layers[0].final_trials"), std::string::npos) << error;
  EXPECT_NE(error.find("re-learns the stale layers: 'base' (its config changed at "
                       "layers[0].final_trials); 'top' (it uses layer 'base', which is stale)"),
            std::string::npos)
      << error;
  EXPECT_EQ(read(dir_ / "out/manifest.json"), manifest_before);
  EXPECT_EQ(read(dir_ / "out/experiment.yaml"), experiment_before);
  EXPECT_FALSE(fs::exists(dir_ / "out/stale"));
}

TEST_F(StackStale, AnInterruptedRelearningIsTakenUpAndNeverMixesOldAndNew) {
  run(testing::two_layer_experiment(), "out", false);
  const std::string top = read(dir_ / "out/layers/top/result.yaml");
  // Interrupted after the manifest marked the layer stale, before its folder moved: the same
  // experiment is given, yet the old result is not taken back as frozen.
  auto m = manifest("out");
  m["layers"][1]["status"] = "stale";
  write("out/manifest.json", m.dump(2) + "\n");
  EXPECT_NE(error_of(testing::two_layer_experiment(), "out", false)
                .find("'top' (manifest.json records it as stale"),
            std::string::npos);
  const std::string progress = run(testing::two_layer_experiment(), "out", true);
  EXPECT_NE(progress.find("stale: 'top' (manifest.json records it as stale"), std::string::npos)
      << progress;
  EXPECT_TRUE(fs::exists(dir_ / "out/stale/top-1/result.yaml"));
  // Learned again from the same config: the same result.
  EXPECT_EQ(read(dir_ / "out/layers/top/result.yaml"), top);
  EXPECT_EQ(manifest("out")["layers"][1]["status"], "finished");
}

TEST_F(StackStale, AResultMadeFromAnotherConfigIsStaleEvenIfExperimentYamlWasEdited) {
  run(testing::two_layer_experiment(), "out", false);
  // experiment.yaml edited by hand to say the changed experiment: the manifest's record of what
  // the result was made from still tells.
  std::string saved = read(dir_ / "out/experiment.yaml");
  const std::size_t first = saved.find("final_trials: 20");
  saved.replace(saved.find("final_trials: 20", first + 1), 16, "final_trials: 21");
  write("out/experiment.yaml", saved);
  const std::string progress = run(changed_layer(1), "out", true);
  EXPECT_NE(progress.find("'top' (its result was made from another config"), std::string::npos)
      << progress;
  expect_layer_as_fresh(changed_layer(1), "top", "out");
}

}  // namespace
}  // namespace laylearn
