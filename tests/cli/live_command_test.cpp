// --live and --live-trace of the real program (docs/report.md, "Live view").
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

#include "../layered/run_fixture.hpp"
#include "run_program.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;
using testing::run_program;

const char* kQuadratic = R"(layer: q
seed: 3
task: {name: noisy_quadratic, optimum: {x: 3, y: -2}, noise_sd: 1}
space:
  - {name: x, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
learner: {name: policy_gradient, policies_per_iteration: 6, include_base: false}
trials_per_policy: 2
budget: {iterations: 6}
)";

// Two traversals a policy would be the layer's; one keeps the test short. About 2 x 1 + 1
// traversals learned, one traced, each some seconds of simulation.
std::string gait_config() {
  return std::string(R"(layer: gait
seed: 5
task: {name: gait_traversal, timed_distance_mm: 1600, turnaround_mm: 1100, time_limit_s: 25}
space_file: )") + LAYLEARN_SOURCE_DIR + R"(/configs/gait-space.yaml
learner: {name: policy_gradient, policies_per_iteration: 2, step_size: 2, include_base: false}
trials_per_policy: 1
budget: {iterations: 1}
final_trials: 1
)";
}

class LiveCommand : public testing::TempDirTest {
 protected:
  testing::Finished run(const std::vector<std::string>& args, const std::string& log) {
    return run_program(args, (dir_ / ("log-" + log)).string());
  }
  static nlohmann::json checkpoint_state(const fs::path& dir) {
    nlohmann::json j = nlohmann::json::parse(read(dir / "checkpoint.json"));
    for (const char* k : {"timings_bytes", "timings_sha256", "sha256"}) j.erase(k);
    return j;
  }
  static void expect_same_run(const fs::path& a, const fs::path& b) {
    for (const char* f : {"config.yaml", "iterations.jsonl", "trials.jsonl", "result.yaml"}) {
      EXPECT_EQ(read(a / f), read(b / f)) << f;
    }
    EXPECT_EQ(checkpoint_state(a), checkpoint_state(b));
  }
};

TEST_F(LiveCommand, LearnNamesThePageWritesItAndLeavesTheRunAsItWas) {
  const std::string cfg = write("q.yaml", kQuadratic).string();
  ASSERT_EQ(run({"learn", cfg, "--out", (dir_ / "plain").string()}, "plain").status, 0);
  const auto f = run({"learn", cfg, "--out", (dir_ / "live").string(), "--live"}, "live");
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.err.find("live view: " + (dir_ / "live" / "live.html").string()), std::string::npos)
      << f.err;
  EXPECT_NE(f.err.find("iteration 6/6: "), std::string::npos);
  EXPECT_NE(f.err.find(", trials 72/72 (+2 final), "), std::string::npos) << f.err;
  const std::string page = read(dir_ / "live" / "live.html");
  EXPECT_NE(page.find("<span id=\"state\" class=\"finished\">finished "), std::string::npos);
  EXPECT_NE(page.find("<td class=\"n\">6/6</td>"), std::string::npos);
  expect_same_run(dir_ / "plain", dir_ / "live");
  EXPECT_FALSE(fs::exists(dir_ / "plain" / "live.html"));
}

TEST_F(LiveCommand, TheLiveTraceIsRefusedOffTheThreadsBackend) {
  const std::string cfg = write("g.yaml", gait_config()).string();
  const fs::path out = dir_ / "refused";
  const auto f =
      run({"learn", cfg, "--out", out.string(), "--live-trace", "--backend", "command"}, "cmd");
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_NE(f.err.find("--live-trace"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("expected the threads backend"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("found the command backend"), std::string::npos) << f.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(LiveCommand, TheLiveTraceIsRefusedForATaskWithoutTraces) {
  const std::string cfg = write("q.yaml", kQuadratic).string();
  const fs::path out = dir_ / "refused";
  const auto f = run({"learn", cfg, "--out", out.string(), "--live-trace"}, "q");
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_NE(f.err.find("a task that records traces"), std::string::npos) << f.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(LiveCommand, AStackHasOnePageForAllItsLayers) {
  const std::string stack = std::string(LAYLEARN_SOURCE_DIR) + "/configs/layered-quadratic.yaml";
  const fs::path out = dir_ / "stack";
  const auto f = run({"run", stack, "--out", out.string(), "--live"}, "stack");
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.err.find("layer 2/2 'top', iteration 15/15: "), std::string::npos) << f.err;
  const std::string page = read(out / "live.html");
  EXPECT_NE(page.find(">finished "), std::string::npos);
  EXPECT_LT(page.find("<a href=\"#run-0\">bottom</a>"), page.find("<a href=\"#run-1\">top</a>"));
  EXPECT_FALSE(fs::exists(out / "layers" / "bottom" / "live.html"));
}

TEST_F(LiveCommand, TheLiveTraceReplaysTheBaseAndChangesNoFileOfTheRun) {
  const std::string cfg = write("g.yaml", gait_config()).string();
  ASSERT_EQ(run({"learn", cfg, "--out", (dir_ / "plain").string()}, "plain").status, 0);
  const fs::path out = dir_ / "traced";
  const auto f = run({"learn", cfg, "--out", out.string(), "--live-trace"}, "traced");
  ASSERT_EQ(f.status, 0) << f.err;
  expect_same_run(dir_ / "plain", out);
  // The traced trial: its own file, one trial, in the page as the replay; not in trials.jsonl.
  const std::string trace = read(out / "live-trace.jsonl");
  ASSERT_FALSE(trace.empty());
  std::istringstream lines(trace);
  for (std::string line; std::getline(lines, line);) {
    ASSERT_EQ(nlohmann::json::parse(line).at("trial"), 0) << line;
  }
  const std::string page = read(out / "live.html");
  EXPECT_NE(page.find("<iframe title=\"replay\" srcdoc=\"&lt;!DOCTYPE html&gt;"),
            std::string::npos);
  EXPECT_NE(page.find("One trial of the base policy after iteration 1 on a seed of its own"),
            std::string::npos);
  EXPECT_NE(page.find("1 traced so far"), std::string::npos);
}

}  // namespace
}  // namespace laylearn
