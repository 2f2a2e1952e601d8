#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

#include "../layered/run_fixture.hpp"
#include "../layered/stack_fixture.hpp"
#include "run_program.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;
using testing::run_program;

std::vector<std::string> sorted_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  std::sort(out.begin(), out.end());
  return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

class RunCommand : public testing::TempDirTest {
 protected:
  testing::Finished run(const std::string& config, const std::string& out,
                        const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"run", config, "--out", (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_program(args, (dir_ / ("log-" + out)).string());
  }
  // Where a stack run is killed: once `file` (relative to the run) holds `needle` `count` times.
  struct KillPoint {
    std::string name;
    fs::path file;
    std::string needle;
    int count;
  };
  static int occurrences(const std::string& text, const std::string& needle) {
    int n = 0;
    for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
    return n;
  }
  // Runs the stack of `config` into `out` and kills it with SIGKILL at `p`, before it finished.
  void expect_overlapping_layer_resumes(const std::string& experiment, const std::string& layer,
                                        const std::vector<std::string>& files);
  void kill_run_at(const std::string& config, const std::string& out, const KillPoint& p) {
    const fs::path file = dir_ / out / p.file;
    const auto killed = testing::kill_when(
        {"run", config, "--out", (dir_ / out).string()}, (dir_ / ("log-" + out)).string(),
        [&] { return occurrences(read(file), p.needle) >= p.count; });
    ASSERT_GE(occurrences(read(file), p.needle), p.count)
        << p.name << ": never saw " << p.needle << " in " << file;
    ASSERT_EQ(killed.status, -SIGKILL) << p.name << ": finished first";
    ASSERT_FALSE(fs::exists(dir_ / out / "report.json")) << p.name;
  }
};

TEST_F(RunCommand, RunsATwoLayerStackEndToEndToAReport) {
  const auto cfg = write("two.yaml", testing::two_layer_experiment()).string();
  const auto f = run(cfg, "out");
  ASSERT_EQ(f.status, 0) << f.err;
  const auto base_at =
      f.err.find("layer 1/2 'base': task noisy_quadratic, learner policy_gradient\n");
  const auto top_at = f.err.find("layer 2/2 'top': task shifted_quadratic");
  ASSERT_NE(base_at, std::string::npos) << f.err;
  ASSERT_NE(top_at, std::string::npos) << f.err;
  EXPECT_NE(f.err.find("iteration 8/8: base score ", base_at), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("iteration 1/8: base score ", top_at), std::string::npos) << f.err;
  EXPECT_EQ(f.out, "learned 2 layers; report: " + (dir_ / "out/report.md").string() + "\n");
  const auto report = nlohmann::json::parse(read(dir_ / "out/report.json"));
  for (const char* layer : {"base", "top"}) {
    const auto& l = report["layers"][layer];
    EXPECT_EQ(l["status"], "finished") << layer;
    EXPECT_EQ(l["curve"].size(), 8u) << layer;
    EXPECT_EQ(l["trials"], 8 * 8 * 2 + 20) << layer;
    EXPECT_EQ(l["final_score"]["interval"], "t") << layer;
    EXPECT_TRUE(fs::exists(dir_ / "out/plots" / (std::string(layer) + ".svg"))) << layer;
  }
  EXPECT_EQ(report["layers"]["top"]["uses"][0], "lower <- base");
  const std::string md = read(dir_ / "out/report.md");
  EXPECT_NE(md.find("## Layer 2: top"), std::string::npos) << md;
  EXPECT_NE(md.find("![learning curve of top](plots/top.svg)"), std::string::npos) << md;
  // A stack directory is never overwritten.
  const auto again = run(cfg, "out");
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("already holds a stack run"), std::string::npos) << again.err;
}

TEST_F(RunCommand, AResumedStackWhoseExperimentChangedRelearnsTheStaleLayersOrRefuses) {
  const auto cfg = write("two.yaml", testing::two_layer_experiment()).string();
  ASSERT_EQ(run(cfg, "out").status, 0);
  std::string changed = testing::two_layer_experiment();
  const auto second = changed.find("final_trials: 20", changed.find("final_trials: 20") + 1);
  changed.replace(second, 16, "final_trials: 21");
  const auto changed_cfg = write("changed.yaml", changed).string();
  const std::string manifest = read(dir_ / "out/manifest.json");
  const auto refused = run(changed_cfg, "out", {"--resume", "--no-relearn"});
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("layers[1].final_trials"), std::string::npos) << refused.err;
  EXPECT_EQ(read(dir_ / "out/manifest.json"), manifest);
  const auto relearned = run(changed_cfg, "out", {"--resume"});
  ASSERT_EQ(relearned.status, 0) << relearned.err;
  EXPECT_NE(relearned.err.find("stale: 'top' (its config changed at layers[1].final_trials)"),
            std::string::npos)
      << relearned.err;
  const auto report = nlohmann::json::parse(read(dir_ / "out/report.json"));
  EXPECT_EQ(report["layers"]["top"]["final_score"]["trials"], 21);
  EXPECT_TRUE(fs::exists(dir_ / "out/stale/top-1/result.yaml"));
}

TEST_F(RunCommand, AStackKilledInEitherLayerOrBetweenResumesToTheSameResultsAndReport) {
  const auto cfg = write("two.yaml", testing::two_layer_experiment(2)).string();
  ASSERT_EQ(run(cfg, "whole").status, 0);
  const std::vector<KillPoint> points = {
      {"lower", "layers/base/iterations.jsonl", "\n", 3},
      {"between", "manifest.json", "\"finished\"", 1},
      {"upper", "layers/top/iterations.jsonl", "\n", 3},
  };
  for (const KillPoint& p : points) {
    const std::string out = "killed-" + p.name;
    ASSERT_NO_FATAL_FAILURE(kill_run_at(cfg, out, p));
    // Where the kill landed: the lower layer unfinished, or frozen with the upper one unfinished.
    EXPECT_EQ(fs::exists(dir_ / out / "layers/base/result.yaml"), p.name != "lower") << p.name;
    EXPECT_FALSE(fs::exists(dir_ / out / "layers/top/result.yaml")) << p.name;
    const auto resumed = run(cfg, out, {"--resume"});
    ASSERT_EQ(resumed.status, 0) << p.name << ": " << resumed.err;
    for (const std::string file :
         {"experiment.yaml", "manifest.json", "report.json", "layers/base/result.yaml",
          "layers/top/result.yaml", "layers/base/iterations.jsonl", "layers/top/iterations.jsonl",
          "layers/base/config.yaml"}) {
      EXPECT_EQ(read(dir_ / out / file), read(dir_ / "whole" / file)) << p.name << ": " << file;
    }
    // The upper layer's config names the lower result by its path in this stack's directory.
    EXPECT_EQ(replaced(read(dir_ / out / "layers/top/config.yaml"), out + "/", "whole/"),
              read(dir_ / "whole/layers/top/config.yaml"))
        << p.name;
    for (const std::string layer : {"base", "top"}) {
      EXPECT_EQ(sorted_lines(read(dir_ / out / "layers" / layer / "trials.jsonl")),
                sorted_lines(read(dir_ / "whole/layers" / layer / "trials.jsonl")))
          << p.name << ": " << layer;
    }
  }
}

// Runs the stack `experiment` whole, then kills it while `layer` learns and once its joint result
// is written (while its parts, the refined lower result with its own measurement, are being made,
// or just after), resumes each and compares the stack's files, `files` of the layer's folder and
// (sorted) its parts' trials with the uninterrupted run's.
void RunCommand::expect_overlapping_layer_resumes(const std::string& experiment,
                                                  const std::string& layer,
                                                  const std::vector<std::string>& files) {
  const auto cfg = write(layer + ".yaml", experiment).string();
  ASSERT_EQ(run(cfg, "whole").status, 0);
  const std::string dir = "layers/" + layer + "/";
  const std::vector<KillPoint> points = {
      {"learning", dir + "iterations.jsonl", "\n", 3},
      {"freezing", dir + "result.yaml", "policy", 1},
  };
  for (const KillPoint& p : points) {
    const std::string out = "killed-" + p.name;
    ASSERT_NO_FATAL_FAILURE(kill_run_at(cfg, out, p));
    const auto resumed = run(cfg, out, {"--resume"});
    ASSERT_EQ(resumed.status, 0) << p.name << ": " << resumed.err;
    std::vector<std::string> all = {"experiment.yaml", "manifest.json", "report.json",
                                    dir + "result.yaml", dir + "iterations.jsonl"};
    for (const std::string& f : files) all.push_back(dir + f);
    for (const std::string& file : all) {
      EXPECT_EQ(read(dir_ / out / file), read(dir_ / "whole" / file)) << p.name << ": " << file;
    }
    for (const auto& f : fs::directory_iterator(dir_ / "whole" / dir / "parts")) {
      if (f.path().extension() != ".jsonl") continue;
      const std::string name = dir + "parts/" + f.path().filename().string();
      EXPECT_EQ(sorted_lines(read(dir_ / out / name)), sorted_lines(read(dir_ / "whole" / name)))
          << p.name << ": " << name;
    }
  }
}

TEST_F(RunCommand, AnOverlappingStackKilledWhileItsUpperLayerLearnsOrFreezesResumesToTheSameFiles) {
  expect_overlapping_layer_resumes(testing::reopening_experiment(2), "top",
                                   {"parts/top.yaml", "parts/base.yaml"});
}

TEST_F(RunCommand, ARefiningStackKilledWhileItsRefineLayerLearnsOrFreezesResumesToTheSameFiles) {
  expect_overlapping_layer_resumes(testing::refining_experiment(2), "base_refined",
                                   {"parts/base.yaml", "parts/base_refined.yaml"});
  EXPECT_EQ(read(dir_ / "killed-learning/layers/top_again/result.yaml"),
            read(dir_ / "whole/layers/top_again/result.yaml"));
  // The report says what the refine layer learned and what it held.
  EXPECT_NE(read(dir_ / "whole/report.md")
                .find("a refinement: learned only lower parameters, lower.a, lower.b, in this task "
                      "with the task's own parameters held at `layers/top/result.yaml`"),
            std::string::npos);
}

TEST_F(RunCommand, AConcurrentStackKilledWhileItsUpperLayerLearnsOrFreezesResumesToTheSameFiles) {
  expect_overlapping_layer_resumes(testing::concurrent_experiment(2), "top",
                                   {"parts/top.yaml", "parts/base.yaml"});
  EXPECT_EQ(sorted_lines(read(dir_ / "killed-learning/layers/top/trials.jsonl")),
            sorted_lines(read(dir_ / "whole/layers/top/trials.jsonl")));
  EXPECT_NE(read(dir_ / "whole/report.md")
                .find("- concurrent: each candidate's lower policy also scored in that layer's "
                      "own task (lower: one trial per 2, weight 0.5)"),
            std::string::npos);
  // Its trials carry the base task's trials they were scored with.
  EXPECT_NE(read(dir_ / "whole/layers/top/trials.jsonl").find("\"concurrent\":{\"lower\":"),
            std::string::npos);
}

TEST_F(RunCommand, ASeamStackKilledWhileItsSeamLayerLearnsOrFreezesResumesToTheSameFiles) {
  expect_overlapping_layer_resumes(testing::seam_experiment(2), "joined",
                                   {"parts/base.yaml", "parts/joined.yaml"});
}

TEST_F(RunCommand, RefusesBadExperimentsWithStatusTwoAMessageAndNoDirectory) {
  const std::string good = testing::two_layer_experiment();
  struct Case {
    const char* what;
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"cycle", "  - name: base\n    task: {name: noisy_quadratic, optimum: {a: 3, b: -2}",
       "  - name: base\n    uses: [top]\n    task: {name: shifted_quadratic, shift: {a: x}",
       "a cycle: base uses top uses base"},
      {"unknown layer", "uses: [base]", "uses: [basis]", "the name of a layer of this file"},
      {"unknown task", "name: shifted_quadratic", "name: shifted_cubic", "one of the tasks {"},
      {"unknown learner", "learner: {name: policy_gradient", "learner: {name: simplex",
       "layers[0].learner.name"},
      {"a uses the task cannot take", "  - name: base\n", "  - name: base\n    uses: [top]\n",
       "task 'noisy_quadratic' takes no lower-layer results"},
      {"duplicate name", "name: top", "name: base", "a name no other layer has"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    ASSERT_NE(text.find(c.from), std::string::npos) << c.what;
    text.replace(text.find(c.from), c.from.size(), c.to);
    const auto cfg = write("bad.yaml", text).string();
    const auto f = run(cfg, "never");
    EXPECT_EQ(f.status, 2) << c.what << ": " << f.err;
    EXPECT_NE(f.err.find("laylearn: error: " + cfg), std::string::npos) << c.what << ": " << f.err;
    EXPECT_NE(f.err.find(c.message), std::string::npos) << c.what << ": " << f.err;
    EXPECT_FALSE(fs::exists(dir_ / "never")) << c.what;
  }
}

TEST_F(RunCommand, ReportsALearnRunAndReplaysChosenTrials) {
  const auto cfg = write("one.yaml", R"(layer: b
task: {name: bernoulli, optimum: {x: 1}}
space:
  - {name: x, initial: 0, increment: 0.5, lower: -5, upper: 5}
learner: {name: policy_gradient, policies_per_iteration: 4}
trials_per_policy: 6
budget: {iterations: 3}
final_trials: 30
)");
  ASSERT_EQ(run_program({"learn", cfg.string(), "--out", (dir_ / "b").string()},
                        (dir_ / "log-learn").string())
                .status,
            0);
  const std::string trace =
      (fs::path(LAYLEARN_SOURCE_DIR) / "tests/report/data/acquisition-trace.jsonl").string();
  auto f = run_program({"report", (dir_ / "b").string(), "--replay", trace, "--trials", "2"},
                       (dir_ / "log-report").string());
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_EQ(f.out, "report: " + (dir_ / "b/report.md").string() + "\n");
  EXPECT_NE(f.err.find("replay of 1 trial(s)"), std::string::npos) << f.err;
  const auto report = nlohmann::json::parse(read(dir_ / "b/report.json"));
  EXPECT_EQ(report["layers"]["b"]["binary"], true);
  EXPECT_EQ(report["layers"]["b"]["final_score"]["interval"], "wilson");
  EXPECT_TRUE(fs::exists(dir_ / "b/replay.html"));
  f = run_program({"report", (dir_ / "b").string(), "--replay", trace, "--trials", "9"},
                  (dir_ / "log-report2").string());
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("numbered 0 to 2"), std::string::npos) << f.err;
  f = run_program({"report", (dir_ / "nowhere").string()}, (dir_ / "log-report3").string());
  EXPECT_EQ(f.status, 2);
}

// The example the docs point to, run as shipped: the top layer ends near the bottom's policy
// moved by (1, 0), as its comment promises.
TEST_F(RunCommand, TheShippedStackConfigLearnsBothLayers) {
  const auto f =
      run(std::string(LAYLEARN_SOURCE_DIR) + "/configs/layered-quadratic.yaml", "shipped");
  ASSERT_EQ(f.status, 0) << f.err;
  const auto report = nlohmann::json::parse(read(dir_ / "shipped/report.json"));
  const auto& bottom = report["layers"]["bottom"]["final_policy"];
  const auto& top = report["layers"]["top"]["final_policy"];
  EXPECT_NEAR(bottom["a"].get<double>(), 3, 1);
  EXPECT_NEAR(bottom["b"].get<double>(), -2, 1);
  EXPECT_NEAR(top["x"].get<double>(), bottom["a"].get<double>() + 1, 1);
  EXPECT_NEAR(top["y"].get<double>(), bottom["b"].get<double>(), 1);
}

}  // namespace
}  // namespace laylearn
