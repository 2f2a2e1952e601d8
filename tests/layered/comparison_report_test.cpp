#include "compare/comparison_report.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compare/comparison_plot.hpp"
#include "report/gnuplot.hpp"

namespace laylearn {
namespace {

RunMeasure run(double final_score, std::vector<CurveSample> curve) {
  RunMeasure m;
  m.final_score = final_score;
  m.trials = curve.back().trials;
  m.robot_seconds = curve.back().robot_seconds;
  m.curve = std::move(curve);
  return m;
}

// Initial 0.2 on both seeds; policy_gradient ends at 0.5, cmaes at 0.6 (the best level).
ComparisonInput input() {
  ComparisonInput in;
  in.config = "c.yaml";
  in.layer = "acq";
  in.task = "bernoulli";
  in.score_unit = "success rate";
  in.budget_trials = 40;
  in.trials_per_policy = 4;
  in.final_trials = 10;
  in.curve_trials = 10;
  in.initial_scores = {0.2, 0.2};
  in.learners.push_back({"cmaes",
                         {{"sigma0", 1}},
                         {run(0.6, {{0, 0, 0, 0.2}, {1, 20, 40, 0.5}, {2, 40, 80, 0.6}}),
                          run(0.6, {{0, 0, 0, 0.2}, {1, 20, 40, 0.6}, {2, 40, 80, 0.6}})}});
  in.learners.push_back({"policy_gradient",
                         {{"step_size", 2}},
                         {run(0.5, {{0, 0, 0, 0.2}, {1, 20, 40, 0.3}, {2, 40, 80, 0.5}}),
                          run(0.5, {{0, 0, 0, 0.2}, {1, 20, 40, 0.4}, {2, 40, 80, 0.5}})}});
  return in;
}

TEST(ComparisonJson, FractionsAreOfTheImprovementToTheBestFinalLevel) {
  const auto j = comparison_json(input());
  EXPECT_EQ(j["best_final"]["learner"], "cmaes");
  EXPECT_DOUBLE_EQ(j["best_final"]["score"].get<double>(), 0.6);
  EXPECT_EQ(j["reference"]["learner"], "policy_gradient");
  EXPECT_DOUBLE_EQ(j["reference"]["score"].get<double>(), 0.5);
  // level(f) = 0.2 + f (0.6 - 0.2)
  EXPECT_NEAR(j["fraction_levels"]["0.5"].get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(j["fraction_levels"]["0.8"].get<double>(), 0.52, 1e-12);
  EXPECT_DOUBLE_EQ(j["fraction_levels"]["1.0"].get<double>(), 0.6);
  const auto& cm = j["learners"]["cmaes"]["trials_to_fraction"];
  EXPECT_EQ(cm["0.5"]["trials"], 20);  // mean curve 0.55 at 20 trials
  EXPECT_EQ(cm["0.5"]["robot_seconds"], 40.0);
  EXPECT_EQ(cm["0.5"]["seeds_reached"], 2);
  EXPECT_EQ(cm["1.0"]["trials"], 40);
  EXPECT_EQ(cm["1.0"]["trials_per_seed"], nlohmann::ordered_json::parse("[40, 20]"));
  const auto& pg = j["learners"]["policy_gradient"];
  EXPECT_EQ(pg["trials_to_fraction"]["0.5"]["trials"], 40);  // 0.35 at 20 < 0.4
  EXPECT_TRUE(pg["trials_to_fraction"]["0.8"]["trials"].is_null());
  EXPECT_EQ(pg["trials_to_fraction"]["0.8"]["seeds_reached"], 0);
  EXPECT_EQ(pg["trials_to_reference"]["trials"], 40);
  EXPECT_EQ(j["learners"]["cmaes"]["trials_to_reference"]["trials"], 20);
  // Identical scores on both seeds: a zero-width interval.
  EXPECT_EQ(pg["final_score_ci95"], nlohmann::ordered_json::parse("[0.5, 0.5]"));
  EXPECT_EQ(pg["curve"].size(), 3u);
  EXPECT_NEAR(pg["curve"][1]["score"].get<double>(), 0.35, 1e-12);
  EXPECT_EQ(pg["runs"][1]["seed"], 2);
}

// When no learner ends above the initial policy, the fractions of an improvement would be levels
// at or below the start, "reached" at 0 trials: none are given, and the page says why.
TEST(ComparisonPlot, BandsStayInsideTheScoreRange) {
  // Two seeds far apart: the t-interval of the mean (t = 12.7 for one degree of freedom) reaches
  // far below 0 and above 1; a success rate cannot, so the drawn band stops at the range.
  ComparisonInput in = input();
  in.learners[1].runs = {run(0.9, {{0, 0, 0, 0.2}, {1, 40, 80, 0.9}}),
                         run(0.1, {{0, 0, 0, 0.2}, {1, 40, 80, 0.1}})};
  in.score_range = ValueRange{0, 1};
  const auto c = comparison_json(in);
  ASSERT_TRUE(c["score_range"].is_array());
  const auto dir = std::filesystem::temp_directory_path() /
                   ("laylearn-comparison-plot-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  plot_comparison(c, dir / "plot", dir / "comparison.svg", gnuplot_program());
  std::ifstream dat(dir / "plot" / "policy_gradient.dat");
  std::string line;
  int rows = 0;
  bool reached_the_bounds = false;
  while (std::getline(dat, line)) {
    std::istringstream cols(line);
    double x = 0, mean = 0, lo = 0, hi = 0;
    ASSERT_TRUE(cols >> x >> mean >> lo >> hi) << line;
    EXPECT_GE(lo, 0.0) << line;
    EXPECT_LE(hi, 1.0) << line;
    reached_the_bounds = reached_the_bounds || (lo == 0.0 && hi == 1.0);
    ++rows;
  }
  EXPECT_GT(rows, 0);
  EXPECT_TRUE(reached_the_bounds);
  // The tables keep the interval as computed.
  EXPECT_LT(c["learners"]["policy_gradient"]["final_score_ci95"][0].get<double>(), 0.0);
  std::filesystem::remove_all(dir);
}

TEST(ComparisonJson, NoImprovementGivesNoFractions) {
  ComparisonInput in = input();
  in.initial_scores = {0.7, 0.7};
  const auto j = comparison_json(in);
  EXPECT_TRUE(j["fraction_levels"].empty());
  EXPECT_TRUE(j["learners"]["cmaes"]["trials_to_fraction"].empty());
  EXPECT_EQ(j["fractions_note"],
            "no learner's final level is above the initial policy's: no improvement to take "
            "fractions of");
  EXPECT_EQ(j["learners"]["cmaes"]["trials_to_reference"]["trials"], 20);
  const std::string md = comparison_markdown(j);
  EXPECT_NE(md.find("No learner's final level is above the initial policy's"), std::string::npos);
  EXPECT_EQ(md.find("| to 0.5"), std::string::npos) << md;
  EXPECT_NE(md.find("| learner | final score | 95% interval | to policy_gradient's level |"),
            std::string::npos)
      << md;
  EXPECT_FALSE(comparison_json(input()).contains("fractions_note"));
}

TEST(ComparisonJson, OneSeedSaysItHasNoInterval) {
  ComparisonInput in = input();
  in.initial_scores.pop_back();
  for (auto& l : in.learners) l.runs.pop_back();
  const auto j = comparison_json(in);
  EXPECT_TRUE(j["learners"]["cmaes"]["final_score_ci95"].is_null());
  EXPECT_EQ(j["learners"]["cmaes"]["final_score_ci95_note"], "one seed: no interval over seeds");
  EXPECT_EQ(j["seeds"], nlohmann::ordered_json::parse("[1]"));
}

TEST(ComparisonMarkdown, TabulatesAndReadsWhoReachesThePolicyGradientFirst) {
  const std::string md = comparison_markdown(comparison_json(input()));
  EXPECT_NE(md.find("| cmaes | 0.600 | [0.600, 0.600] | 20 (2/2) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| policy_gradient | 0.500 |"), std::string::npos) << md;
  EXPECT_NE(md.find("cmaes 20 (0.5 x policy_gradient's), policy_gradient 40."), std::string::npos)
      << md;
  EXPECT_NE(md.find("not reached (0/2)"), std::string::npos) << md;
}

}  // namespace
}  // namespace laylearn
