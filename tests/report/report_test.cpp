#include "report/report.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "../layered/run_fixture.hpp"
#include "core/errors.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

// A learning run written by hand (docs/run-directory.md): two iterations of a binary task, the
// first with its base among the policies, the second without, then 10 final trials.
class Report : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    fs::create_directories(dir_ / "run");
    write("run/config.yaml", R"(layer: acq
seed: 9
robots: 1
task: {name: bernoulli, optimum: {d: 150}}
space:
  - {name: d, unit: mm, initial: 200, increment: 10, lower: 50, upper: 500}
learner: {name: policy_gradient}
trials_per_policy: 4
budget: {iterations: 2}
final_trials: 10
)");
    auto trial = [](int v) {
      return "{\"value\":" + std::to_string(v) + ",\"robot_seconds\":2,\"detail\":{}}";
    };
    const std::string base_trials =
        "[" + trial(1) + "," + trial(0) + "," + trial(0) + "," + trial(0) + "]";
    const std::string good_trials =
        "[" + trial(1) + "," + trial(1) + "," + trial(1) + "," + trial(0) + "]";
    write(
        "run/iterations.jsonl",
        R"({"iteration":0,"learner":"policy_gradient","base":{"d":200},"policies":[{"values":{"d":200},"score":0.25,"trials":)" +
            base_trials + R"(},{"values":{"d":190},"score":0.75,"trials":)" + good_trials +
            R"(}],"next_base":{"d":180}})" + "\n" +
            R"({"iteration":1,"learner":"policy_gradient","base":{"d":180},"policies":[{"values":{"d":170},"score":0.75,"trials":)" +
            good_trials + R"(},{"values":{"d":190},"score":0.25,"trials":)" + base_trials +
            R"(}],"next_base":{"d":170}})" + "\n");
    std::string trials;
    for (int i = 0; i < 16; ++i)
      trials += R"({"iteration":0,"policy":0,"trial":0,"value":0,"robot_seconds":2,"detail":{}})"
                "\n";
    for (int k = 0; k < 10; ++k) {
      trials += R"({"iteration":"final","policy":0,"trial":)" + std::to_string(k) + R"(,"value":)" +
                (k < 7 ? "1" : "0") +
                R"(,"robot_seconds":2,"detail":{}})"
                "\n";
    }
    write("run/trials.jsonl", trials);
    write("run/result.yaml",
          "policy:\n  d: 170\ntask: \"bernoulli\"\nlayer: \"acq\"\nscore: 0.7\n"
          "score_unit: \"success rate\"\nfinal_trials: 10\niterations: 2\n"
          "trials: 26\nrobot_seconds: 52\nseed: 9\n");
  }
};

TEST_F(Report, ReadsTheNumbersOfARunWithWilsonIntervalsForSuccessRates) {
  std::ostringstream log;
  const ReportFiles files = write_report(dir_ / "run", log);
  const auto j = nlohmann::json::parse(read(files.json));
  EXPECT_EQ(j["run"]["kind"], "learn");
  EXPECT_EQ(j["run"]["seed"], 9);
  const auto& l = j["layers"]["acq"];
  EXPECT_EQ(l["status"], "finished");
  EXPECT_EQ(l["task"], "bernoulli");
  EXPECT_EQ(l["binary"], true);
  EXPECT_EQ(l["initial_policy"]["d"], 200);
  EXPECT_EQ(l["final_policy"]["d"], 170);
  EXPECT_EQ(l["trials"], 26);
  EXPECT_EQ(l["robot_seconds"], 52);
  // 7 of 10: Wilson [0.396778, 0.892209].
  EXPECT_EQ(l["final_score"]["value"], 0.7);
  EXPECT_EQ(l["final_score"]["trials"], 10);
  EXPECT_EQ(l["final_score"]["interval"], "wilson");
  EXPECT_NEAR(l["final_score"]["ci95"][0].get<double>(), 0.396778, 1e-6);
  EXPECT_NEAR(l["final_score"]["ci95"][1].get<double>(), 0.892209, 1e-6);
  // Iteration 0: its base (d = 200) was evaluated: 1 of 4. Iteration 1: the base (180) was not,
  // so the mean of the batch, 0.5, over its 8 trials (4 successes).
  ASSERT_EQ(l["curve"].size(), 2u);
  EXPECT_EQ(l["curve"][0]["source"], "base");
  EXPECT_EQ(l["curve"][0]["score"], 0.25);
  EXPECT_EQ(l["curve"][0]["trials"], 4);
  EXPECT_NEAR(l["curve"][0]["ci95"][1].get<double>(), wilson95(1, 4).hi, 1e-12);
  EXPECT_EQ(l["curve"][1]["source"], "batch mean");
  EXPECT_EQ(l["curve"][1]["score"], 0.5);
  EXPECT_EQ(l["curve"][1]["trials"], 8);
  EXPECT_NEAR(l["curve"][1]["ci95"][0].get<double>(), wilson95(4, 8).lo, 1e-12);

  const std::string md = read(files.markdown);
  EXPECT_NE(md.find("| d | mm | 200 | 170 |"), std::string::npos) << md;
  EXPECT_NE(md.find("final score: **0.7** (success rate) over 10 fresh trials of the learned "
                    "policy, Wilson 95% interval [0.3968, 0.8922]"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("robot time: 52 s (0 h 00 min)"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | 0.5 | batch mean | 8 | [0.2152, 0.7848] |"), std::string::npos) << md;
  ASSERT_EQ(files.plots.size(), 1u) << log.str();
  const std::string svg = read(files.plots[0]);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(md.find("![learning curve of acq](plots/acq.svg)"), std::string::npos);
}

TEST_F(Report, NamesTheLowerParametersALayerReopened) {
  std::string config = read(dir_ / "run/config.yaml");
  config.replace(config.find("task: {name: bernoulli, optimum: {d: 150}}"), 42,
                 "task: {name: shifted_quadratic, lower: {a: 1, b: 2}, shift: {d: a}, "
                 "reopen: {lower: [a, b]}}");
  write("run/config.yaml", config);
  std::ostringstream log;
  const ReportFiles files = write_report(dir_ / "run", log);
  const auto j = nlohmann::json::parse(read(files.json));
  EXPECT_EQ(j["layers"]["acq"]["reopened"], nlohmann::json::parse(R"(["lower.a", "lower.b"])"));
  EXPECT_NE(read(files.markdown)
                .find("- re-opened from below, learned with its own parameters: lower.a, lower.b"),
            std::string::npos);
  // A layer that re-opens nothing has no such key.
  config.replace(config.find("reopen: {lower: [a, b]}"), 23, "offset: {d: 0}");
  write("run/config.yaml", config);
  const ReportFiles plain = write_report(dir_ / "run", log);
  EXPECT_FALSE(nlohmann::json::parse(read(plain.json))["layers"]["acq"].contains("reopened"));
}

TEST_F(Report, ExtrasAreMergedForTheCommandsThatAddPaperTables) {
  std::ostringstream log;
  ReportExtras extras;
  extras.json["gaits"] = {{"A", {{"speed_mm_s", 315}}}};
  extras.markdown = "## Table III\n";
  const ReportFiles files = write_report(dir_ / "run", log, extras);
  const auto j = nlohmann::json::parse(read(files.json));
  EXPECT_EQ(j["gaits"]["A"]["speed_mm_s"], 315);
  EXPECT_TRUE(j.contains("layers"));
  EXPECT_NE(read(files.markdown).find("\n## Table III\n"), std::string::npos);
}

TEST_F(Report, TextFromTheRunIsEscapedInTheMarkdown) {
  std::string config = read(dir_ / "run/config.yaml");
  config.replace(config.find("unit: mm"), 8, "unit: \"<img src=x onerror=alert(1)>|**\"");
  write("run/config.yaml", config);
  std::string result = read(dir_ / "run/result.yaml");
  result.replace(result.find("\"success rate\""), 14, "\"<script>x</script>\"");
  write("run/result.yaml", result);
  std::ostringstream log;
  const std::string md = read(write_report(dir_ / "run", log).markdown);
  EXPECT_EQ(md.find("<img"), std::string::npos) << md;
  EXPECT_EQ(md.find("<script"), std::string::npos) << md;
  EXPECT_NE(md.find("| d | &lt;img src=x onerror=alert(1)&gt;\\|\\*\\* | 200 | 170 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("(&lt;script&gt;x&lt;/script&gt;)"), std::string::npos) << md;
}

TEST_F(Report, ALayerNameThatIsNoPlainFolderNameIsRefusedAndNothingIsWritten) {
  std::string config = read(dir_ / "run/config.yaml");
  config.replace(config.find("layer: acq"), 10, "layer: ../../x");
  write("run/config.yaml", config);
  std::ostringstream log;
  try {
    write_report(dir_ / "run", log);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run/config.yaml:1: key 'layer': expected a layer name "
                                         "of letters, digits, '_', '-' or '.' (a folder name), "
                                         "found '../../x'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "run/plots"));
  EXPECT_FALSE(fs::exists(dir_ / "run/report.md"));
  EXPECT_FALSE(fs::exists(dir_.parent_path() / "x.svg"));
}

TEST_F(Report, RefusesADirectoryThatIsNoRun) {
  std::ostringstream log;
  EXPECT_THROW(write_report(dir_, log), InputError);
}

TEST(Plot, ScriptCarriesEveryPointAndBarsOnlyWhereGiven) {
  Plot p;
  p.title = "it's a curve";
  p.series.push_back(
      {"with bars", {{1, 0.25, 0.1, 0.5}, {2, 0.5, std::nullopt, std::nullopt}}, true});
  p.series.push_back({"plain", {{1, 2, std::nullopt, std::nullopt}}, false});
  p.y_range = {0.0, 1.0};
  const std::string g = gnuplot_script(p, "/tmp/x.svg");
  EXPECT_NE(g.find("set title 'it''s a curve'"), std::string::npos) << g;
  EXPECT_NE(g.find("$s0 << EOD\n1 0.25 0.1 0.5\n2 0.5 0.5 0.5\nEOD\n"), std::string::npos) << g;
  EXPECT_NE(g.find("$s1 << EOD\n1 2\nEOD\n"), std::string::npos) << g;
  EXPECT_NE(g.find("$s0 using 1:2:3:4 with yerrorlines"), std::string::npos) << g;
  EXPECT_NE(g.find("$s1 using 1:2 with points"), std::string::npos) << g;
  EXPECT_NE(g.find("set yrange [0:1]"), std::string::npos) << g;
}

}  // namespace
}  // namespace laylearn
