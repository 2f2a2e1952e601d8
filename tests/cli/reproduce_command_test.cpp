// `laylearn reproduce` on a tiny plan (the real robot tasks, one iteration of each layer, one or
// two trials an evaluation): end to end, killed and resumed, and bad plans refused.
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>

#include "../layered/run_fixture.hpp"
#include "reproduce/plan.hpp"
#include "run_program.hpp"
#include "tiny_reproduction.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;
using testing::run_program;
using testing::tiny_plan;
using testing::tiny_stack;

std::size_t count_lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

class ReproduceCommand : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    plan_ = write("plan.yaml", tiny_plan(write("stack.yaml", tiny_stack()).string())).string();
  }
  testing::Finished reproduce(const std::string& out, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"reproduce", "--plan", plan_, "--out", (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_program(args, (dir_ / ("log-" + out)).string());
  }
  std::string plan_;
};

TEST_F(ReproduceCommand, RunsEndToEndKilledOrCutResumesToTheSameReport) {
  const auto f = reproduce("whole");
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_EQ(f.out, "report: " + (dir_ / "whole/report.md").string() + "\n");
  for (const char* needle :
       {"layer 1/6 'gait_A'", "layer 6/6 'acquisition_C'", "evaluations 1-4/",
        "ball acquisition on gait B", "(traced)", "reproduce: finished; report: "}) {
    EXPECT_NE(f.err.find(needle), std::string::npos) << needle << "\n" << f.err;
  }
  const auto report = nlohmann::json::parse(read(dir_ / "whole/report.json"));
  ASSERT_EQ(report["layers"].size(), 6u);
  const auto in01 = [](const nlohmann::json& v) {
    return v.is_number() && v.get<double>() >= 0 && v.get<double>() <= 1;
  };
  for (const char* g : {"A", "B", "C"}) {
    const auto& j = report["gaits"][g];
    EXPECT_GT(j["speed_mm_s"].get<double>(), 0) << g;
    EXPECT_GT(j["initial_speed_mm_s"].get<double>(), 0) << g;
    EXPECT_TRUE(in01(j["initial_policy_success"])) << g;
    EXPECT_TRUE(in01(j["best_success"])) << g;
    EXPECT_EQ(j["best_policy"].size(), 5u) << g;
    EXPECT_EQ(j["initial_policy_trials"], std::string(g) == "A" ? 4 : 1) << g;  // 2 x 2, or 1
  }
  const auto& curve = report["gaits"]["A"]["curve"];
  ASSERT_EQ(curve.size(), 2u);  // the initial policy, then the policy after the one iteration
  for (const auto& p : curve) {
    EXPECT_TRUE(in01(p["success"]));
    EXPECT_LE(p["ci95"][0].get<double>(), p["ci95"][1].get<double>());
    EXPECT_EQ(p["trials"], 2);
  }
  EXPECT_EQ(curve[1]["learning_trials"], 3);  // 3 policies x 1 trial
  ASSERT_EQ(report["cross_gait"].size(), 2u);
  for (const auto& c : report["cross_gait"]) {
    EXPECT_EQ(c["policy_from"], "A");
    EXPECT_TRUE(in01(c["success"]));
  }
  EXPECT_EQ(report["cross_gait"][0]["gait"], "B");
  EXPECT_TRUE(report["gaits"]["B"].find("curve") == report["gaits"]["B"].end());
  const std::string md = read(dir_ / "whole/report.md");
  for (const char* needle : {"### Table III", "### Table IV", "### Fig. 5", "77.0%", "91.0%",
                             "![Fig. 5, gait A](plots/fig5.svg)"}) {
    EXPECT_NE(md.find(needle), std::string::npos) << needle;
  }
  EXPECT_TRUE(fs::exists(dir_ / "whole/plots/fig5.svg"));
  EXPECT_TRUE(fs::exists(dir_ / "whole/replay.html"));
  EXPECT_FALSE(read(dir_ / "whole/layers/acquisition_A/traces.jsonl").empty());
  const std::string evaluations = read(dir_ / "whole/evaluations.jsonl");
  const std::size_t planned = count_lines(evaluations);
  // At least the 4 speeds, 2 x 2 on gait A, 2 on B and C, the traces (identical evaluations,
  // e.g. a learned policy equal to the initial one, run once).
  ASSERT_GE(planned, 9u);

  // Killed by SIGKILL once a few evaluations are logged, then resumed.
  ASSERT_EQ(testing::kill_after_lines(
                {"reproduce", "--plan", plan_, "--out", (dir_ / "killed").string()},
                (dir_ / "log-killed").string(), dir_ / "killed/evaluations.jsonl", 3, 120000)
                .status,
            -SIGKILL)
      << "finished before the kill";
  ASSERT_FALSE(fs::exists(dir_ / "killed/report.json"));
  const auto resumed = reproduce("killed", {"--resume"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("finished earlier"), std::string::npos) << resumed.err;

  // Cut by hand: the last evaluations gone, a torn line in their place, no report.
  fs::copy(dir_ / "whole", dir_ / "cut", fs::copy_options::recursive);
  std::string head = evaluations;
  for (int k = 0; k < 3; ++k) head.erase(head.rfind('\n', head.size() - 2) + 1);
  std::ofstream(dir_ / "cut/evaluations.jsonl", std::ios::binary | std::ios::trunc)
      << head << "{\"id\":\"tor";
  fs::remove(dir_ / "cut/report.json");
  fs::remove(dir_ / "cut/report.md");
  const auto cut = reproduce("cut", {"--resume", "--robots", "1"});
  ASSERT_EQ(cut.status, 0) << cut.err;
  EXPECT_NE(cut.err.find(std::to_string(planned - 3) + " finished earlier"), std::string::npos)
      << cut.err;

  // A resumed reproduction keeps its plan.
  std::string changed = read(plan_);
  changed.replace(changed.find("repeat_trials: 2"), 16, "repeat_trials: 3");
  const auto other = write("changed.yaml", changed).string();
  const auto refused =
      run_program({"reproduce", "--plan", other, "--out", (dir_ / "cut").string(), "--resume"},
                  (dir_ / "log-changed").string());
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("evaluations.repeat_trials"), std::string::npos) << refused.err;

  for (const std::string out : {"killed", "cut"}) {
    for (const std::string file :
         {"report.json", "evaluations.jsonl", "reproduce-plan.json", "manifest.json",
          "layers/acquisition_A/traces.jsonl", "layers/acquisition_C/result.yaml"}) {
      EXPECT_EQ(read(dir_ / out / file), read(dir_ / "whole" / file)) << out << ": " << file;
    }
  }
}

// A plan of gait A alone (the main job's shape): two layers, Table III's gait A rows and Fig. 5,
// no Table IV.
TEST_F(ReproduceCommand, APlanOfGaitAAloneLearnsTwoLayersAndSaysTableIVWasNotMeasured) {
  std::string text = read(plan_);
  text.replace(text.find("evaluations:"), 12, "gaits: [A]\nevaluations:");
  const auto plan = write("a-plan.yaml", text).string();
  const auto f = run_program({"reproduce", "--plan", plan, "--out", (dir_ / "a").string()},
                             (dir_ / "log-a").string());
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.err.find("for gaits A (2 layers)"), std::string::npos) << f.err;
  const auto report = nlohmann::json::parse(read(dir_ / "a/report.json"));
  EXPECT_EQ(report["layers"].size(), 2u);
  EXPECT_EQ(report["gaits"].size(), 1u);
  EXPECT_TRUE(report["gaits"].contains("A"));
  EXPECT_EQ(report["cross_gait"].size(), 0u);
  const std::string md = read(dir_ / "a/report.md");
  EXPECT_NE(md.find("Not measured: this plan learns gait A only"), std::string::npos);
  EXPECT_EQ(md.find("| B | initial |"), std::string::npos);
  // The outcome leads: right under the title, before any section, with report.json's numbers.
  const std::size_t lead = md.find("**In short.**");
  ASSERT_NE(lead, std::string::npos);
  EXPECT_LT(lead, md.find("\n## "));
  const auto percent = [](double v) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << 100 * v << "%";
    return s.str();
  };
  const auto& a = report["gaits"]["A"];
  const std::string line =
      "initial policy " + percent(a["initial_policy_success"].get<double>());
  EXPECT_NE(md.find(line), std::string::npos) << line << "\n" << md.substr(0, 1500);
  EXPECT_NE(md.find("learned " + percent(a["best_success"].get<double>())), std::string::npos);
  EXPECT_NE(md.find("Paper: 26.0% -> 77.0%"), std::string::npos);
  // What each layer was given to learn with, and how many of the captures were chin traps.
  EXPECT_NE(md.find("learned walking on each (gait_A "), std::string::npos) << md.substr(0, 800);
  EXPECT_NE(md.find(" a policy"), std::string::npos);
  EXPECT_NE(md.find("Captures with the ball under the chin: "), std::string::npos);
}

TEST_F(ReproduceCommand, RefusesBadPlansWithStatusTwoNamingTheKey) {
  struct Case {
    const char* what;
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"repeats 0", "repeats: 2", "repeats: 0", "evaluations.repeats"},
      {"unknown key", "cross_trials: 1", "cross_trails: 1", "cross_trails"},
      {"not a number", "curve_trials: 2", "curve_trials: many", "evaluations.curve_trials"},
      {"no stack", "stack: ", "stack: /nonexistent/", "stack"},
      {"gaits not from A", "evaluations:", "gaits: [B]\nevaluations:", "gaits"},
      {"gaits out of order", "evaluations:", "gaits: [A, C]\nevaluations:", "gaits"},
  };
  const std::string good = read(plan_);
  for (const Case& c : cases) {
    std::string text = good;
    ASSERT_NE(text.find(c.from), std::string::npos) << c.what;
    text.replace(text.find(c.from), c.from.size(), c.to);
    const auto bad = write("bad.yaml", text).string();
    const auto f = run_program({"reproduce", "--plan", bad, "--out", (dir_ / "never").string()},
                               (dir_ / "log-bad").string());
    EXPECT_EQ(f.status, 2) << c.what << ": " << f.err;
    EXPECT_NE(f.err.find("laylearn: error: " + bad), std::string::npos) << c.what << ": " << f.err;
    EXPECT_NE(f.err.find(c.message), std::string::npos) << c.what << ": " << f.err;
    EXPECT_FALSE(fs::exists(dir_ / "never")) << c.what;
  }
  // A stack that is not the paper's two layers.
  std::string stack = tiny_stack();
  stack.replace(stack.find("- name: acquisition"), 19, "- name: capture");
  const auto other = write("other-stack.yaml", stack).string();
  const auto plan = write("other-plan.yaml", tiny_plan(other)).string();
  auto f = run_program({"reproduce", "--plan", plan, "--out", (dir_ / "never").string()},
                       (dir_ / "log-other").string());
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_NE(f.err.find(other), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("two layers: 'gait'"), std::string::npos) << f.err;
  // An overlapping stack: the reproduction measures the paper's sequential layers.
  std::string overlapping = tiny_stack();
  const std::string uses = "    uses: [gait]\n";
  overlapping.insert(overlapping.find(uses) + uses.size(),
                     "    reopen: [{layer: gait, parameters: [front_body_height]}]\n");
  const auto reopening = write("reopening-stack.yaml", overlapping).string();
  const auto reopening_plan = write("reopening-plan.yaml", tiny_plan(reopening)).string();
  f = run_program({"reproduce", "--plan", reopening_plan, "--out", (dir_ / "never").string()},
                  (dir_ / "log-reopen").string());
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_NE(f.err.find("no reopen: (the paper's layers are sequential"), std::string::npos)
      << f.err;
  f = run_program({"reproduce", "--quick", "--plan", plan_, "--out", (dir_ / "never").string()},
                  (dir_ / "log-both").string());
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_FALSE(fs::exists(dir_ / "never"));
}

// The shipped plans read, with the paper's evaluation sizes in the full one.
TEST(ReproducePlan, TheShippedPlansReadAndTheFullOneHasThePapersSizes) {
  const ReproducePlan full = read_reproduce_plan(full_plan_path(), std::nullopt, std::nullopt);
  EXPECT_EQ(full.stack.filename(), "paper.yaml");
  EXPECT_EQ(full.sizes.repeats * full.sizes.repeat_trials, 500);  // gait A's Table III entry
  EXPECT_EQ(full.sizes.curve_trials, 100);                        // Fig. 5's evaluations
  EXPECT_EQ(full.sizes.table_trials, 100);
  EXPECT_EQ(full.sizes.cross_trials, 100);
  ASSERT_EQ(full.experiment.layers.size(), 6u);
  // The gaits first (no acquisition setting can touch them), then the acquisition layers.
  EXPECT_EQ(full.experiment.layers[2].name, "gait_C");
  EXPECT_EQ(full.experiment.layers[3].name, "acquisition_A");
  EXPECT_EQ(full.experiment.layers[3].uses[0].layer, "gait_A");
  EXPECT_EQ(full.experiment.layers[5].uses[0].layer, "gait_C");
  const ReproducePlan quick = read_reproduce_plan(quick_plan_path(), 7, 1);
  EXPECT_EQ(quick.stack.filename(), "paper-quick.yaml");
  EXPECT_EQ(quick.experiment.seed, 7u);
  EXPECT_EQ(quick.experiment.robots, 1);
}

}  // namespace
}  // namespace laylearn
