// `laylearn stats`: the intervals of core/stats.hpp on the command line, checked against values
// worked by hand, and bad input refused with status 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_program.hpp"
#include "run_script.hpp"

namespace laylearn {
namespace {

// The program with `args`; its output files named for the running test (tests run in parallel).
testing::Finished program(const std::vector<std::string>& args) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return testing::run_program(args, ::testing::TempDir() + "stats-" + info->name());
}

nlohmann::json stats(const std::vector<std::string>& args) {
  std::vector<std::string> all{"stats"};
  all.insert(all.end(), args.begin(), args.end());
  const auto run = program(all);
  EXPECT_EQ(run.status, 0) << run.err;
  return nlohmann::json::parse(run.out);
}

TEST(StatsCommand, MeanAndTIntervalAsWorkedByHand) {
  // 1..5: mean 3, s = 1.5811, t(0.975, 4) = 2.7764, half-width 2.7764 x 1.5811 / sqrt(5) = 1.9632.
  const auto r = stats({"mean", "1", "2", "3", "4", "5"});
  EXPECT_EQ(r["n"], 5);
  EXPECT_DOUBLE_EQ(r["mean"].get<double>(), 3.0);
  EXPECT_NEAR(r["ci95"][0].get<double>(), 1.0368, 1e-4);
  EXPECT_NEAR(r["ci95"][1].get<double>(), 4.9632, 1e-4);
  // One value has no interval.
  EXPECT_TRUE(stats({"mean", "0.25"})["ci95"].is_null());
}

TEST(StatsCommand, MeanReadsStandardInputWhenGivenNoValues) {
  const auto run =
      testing::run_command("printf '1\\n2 3\\n\\t4\\n5\\n' | " LAYLEARN_BINARY " stats mean");
  ASSERT_EQ(run.status, 0);
  EXPECT_EQ(nlohmann::json::parse(run.out), stats({"mean", "1", "2", "3", "4", "5"}));
}

TEST(StatsCommand, WilsonAsWorkedByHand) {
  // 7 of 12, z = 1.96: centre (7/12 + z^2/24) / (1 + z^2/12) = 0.5631, half-width 0.2436.
  const auto r = stats({"wilson", "7", "12"});
  EXPECT_EQ(r["trials"], 12);
  EXPECT_EQ(r["successes"], 7);
  EXPECT_DOUBLE_EQ(r["rate"].get<double>(), 7.0 / 12.0);
  EXPECT_NEAR(r["ci95"][0].get<double>(), 0.3195, 1e-4);
  EXPECT_NEAR(r["ci95"][1].get<double>(), 0.8067, 1e-4);
  // No trials: no rate, and the interval says nothing.
  const auto none = stats({"wilson", "0", "0"});
  EXPECT_TRUE(none["rate"].is_null());
  EXPECT_EQ(none["ci95"], nlohmann::json::array({0.0, 1.0}));
}

TEST(StatsCommand, TQuantileOfTheTables) {
  // Student's t tables: t(0.975, 11) = 2.201, t(0.975, 4) = 2.776, t(0.95, 10) = 1.812.
  EXPECT_NEAR(stats({"t-quantile", "11"})["t"].get<double>(), 2.2010, 1e-4);
  EXPECT_NEAR(stats({"t-quantile", "4"})["t"].get<double>(), 2.7764, 1e-4);
  EXPECT_NEAR(stats({"t-quantile", "10", "--p", "0.95"})["t"].get<double>(), 1.8125, 1e-4);
}

TEST(StatsCommand, BadInputIsRefusedWithStatusTwoAndNamed) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"stats", "mean", "1", "x2"}, "VALUES value 2"},
      {{"stats", "mean", "1", "nan"}, "a finite number"},
      {{"stats", "wilson", "8", "7"}, "at most TRIALS"},
      {{"stats", "wilson", "1.5", "7"}, "a whole number"},
      {{"stats", "wilson", "-1", "7"}, "a whole number"},
      {{"stats", "t-quantile", "0"}, "a number > 0"},
      {{"stats", "t-quantile", "3", "--p", "1"}, "0 < P < 1"},
  };
  for (const auto& [args, says] : cases) {
    const auto run = program(args);
    EXPECT_EQ(run.status, 2) << args[2] << " " << args[3];
    EXPECT_NE(run.err.find(says), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
  const auto empty = testing::run_command(": | " LAYLEARN_BINARY " stats mean 2>&1");
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.out.find("at least one number"), std::string::npos) << empty.out;
}

}  // namespace
}  // namespace laylearn
