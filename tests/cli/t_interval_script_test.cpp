// scripts/t_interval.py, the scripts' 95% t-intervals, against src/core/stats.hpp's rule: one t
// quantile for the whole project, whichever language computes the interval.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/stats.hpp"
#include "run_script.hpp"

namespace laylearn {
namespace {

// Runs Python code with scripts/ on the import path; its stdout.
std::string python(const std::string& code) {
  const auto run = testing::run_python(
      "import sys; sys.path.insert(0, '" LAYLEARN_SOURCE_DIR "/scripts'); " + code);
  EXPECT_EQ(run.status, 0) << code;
  return run.out;
}

TEST(TIntervalScript, QuantilesAreTheCoreOnesForEveryDegreeOfFreedom) {
  // Degrees of freedom a table would round down: 11 (12 trials), 23, 99 (100 trials).
  for (const int df : {1, 4, 11, 23, 99}) {
    const double py = std::stod(
        python("from t_interval import t95; print(repr(t95(" + std::to_string(df) + ")))"));
    EXPECT_NEAR(py, student_t_quantile(0.975, df), 1e-9) << "df " << df;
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
  EXPECT_NEAR(m, core.mean, 1e-12);
  EXPECT_NEAR(lo, core.ci95->first, 1e-12);
  EXPECT_NEAR(hi, core.ci95->second, 1e-12);
}

TEST(TIntervalScript, RefusesNoDegreesOfFreedom) {
  const auto run = testing::run_python("import sys; sys.path.insert(0, '" LAYLEARN_SOURCE_DIR
                                       "/scripts'); from t_interval import t95; t95(0)");
  EXPECT_NE(run.status, 0);
}

}  // namespace
}  // namespace laylearn
