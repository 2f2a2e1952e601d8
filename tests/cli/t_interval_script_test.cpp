// scripts/t_interval.py, the scripts' 95% intervals, against src/core/stats.hpp's: the script
// takes them from `laylearn stats`, so one rule and one t quantile serve the whole project.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/stats.hpp"
#include "run_script.hpp"

namespace laylearn {
namespace {

// scripts/ on the import path and the program under test as the one the script asks.
const std::string kPrelude = "import os, sys; os.environ['LAYLEARN'] = '" LAYLEARN_BINARY
                             "'; sys.path.insert(0, '" LAYLEARN_SOURCE_DIR "/scripts'); ";

// Runs Python code after kPrelude; its stdout.
std::string python(const std::string& code) {
  const auto run = testing::run_python(kPrelude + code);
  EXPECT_EQ(run.status, 0) << code;
  return run.out;
}

TEST(TIntervalScript, QuantilesAreTheCoreOnesForEveryDegreeOfFreedom) {
  // Degrees of freedom a table would round down: 11 (12 trials), 23, 99 (100 trials).
  for (const int df : {1, 4, 11, 23, 99}) {
    const double py = std::stod(
        python("from t_interval import t95; print(repr(t95(" + std::to_string(df) + ")))"));
    EXPECT_EQ(py, student_t_quantile(0.975, df)) << "df " << df;
  }
  // The hand-checkable values: t(0.975, 4) = 2.7764, t(0.975, 11) = 2.2010 (not 2.228, df 10's).
  EXPECT_NEAR(student_t_quantile(0.975, 11), 2.2010, 1e-4);
}

TEST(TIntervalScript, MeanIntervalIsTheCoreOne) {
  const std::string out = python(
      "from t_interval import mean_ci95; m, ci = mean_ci95([0.13, 0.28, 0.11, 0.09, 0.21]); "
      "print(repr(m), repr(ci[0]), repr(ci[1]))");
  const std::vector<double> xs{0.13, 0.28, 0.11, 0.09, 0.21};
  const auto core = mean_t95(xs);
  ASSERT_TRUE(core.ci95.has_value());
  double m = 0, lo = 0, hi = 0;
  ASSERT_EQ(std::sscanf(out.c_str(), "%lf %lf %lf", &m, &lo, &hi), 3) << out;
  EXPECT_EQ(m, core.mean);
  EXPECT_EQ(lo, core.ci95->first);
  EXPECT_EQ(hi, core.ci95->second);
  // One sample: the mean, and an interval of no width.
  EXPECT_EQ(python("from t_interval import mean_ci95; print(mean_ci95([2.5]))"),
            "(2.5, [2.5, 2.5])\n");
}

TEST(TIntervalScript, WilsonIsTheCoreOne) {
  const std::string out = python(
      "from t_interval import wilson95; lo, hi = wilson95(7, 12); print(repr(lo), repr(hi))");
  double lo = 0, hi = 0;
  ASSERT_EQ(std::sscanf(out.c_str(), "%lf %lf", &lo, &hi), 2) << out;
  const auto core = wilson_interval(7, 12);
  EXPECT_EQ(lo, core.first);
  EXPECT_EQ(hi, core.second);
}

TEST(TIntervalScript, SaysWhichProgramItLacks) {
  const auto run = testing::run_python(
      "import os, sys; os.environ['LAYLEARN'] = '/nonexistent/laylearn'; sys.path.insert(0, "
      "'" LAYLEARN_SOURCE_DIR
      "/scripts'); from t_interval import mean_ci95; mean_ci95([1.0, 2.0])");
  EXPECT_EQ(run.status, 2);
}

TEST(TIntervalScript, RefusesNoDegreesOfFreedom) {
  const auto run = testing::run_python(kPrelude + "from t_interval import t95; t95(0)");
  EXPECT_NE(run.status, 0);
}

}  // namespace
}  // namespace laylearn
