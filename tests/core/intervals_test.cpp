#include "core/stats.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace laylearn {
namespace {

TEST(Wilson, MatchesHandWorkedIntervals) {
  // (p + z^2/2n) / (1 + z^2/n) +- z / (1 + z^2/n) sqrt(p(1-p)/n + z^2/4n^2), z = 1.959964.
  Interval i = wilson95(77, 100);  // the paper's 77% for gait A, had it been 100 trials
  EXPECT_NEAR(i.lo, 0.678456, 1e-6);
  EXPECT_NEAR(i.hi, 0.841567, 1e-6);
  EXPECT_EQ(i.method, "wilson");
  i = wilson95(0, 10);  // the "rule of three"-like upper bound, never a negative lower one
  EXPECT_EQ(i.lo, 0);
  EXPECT_NEAR(i.hi, 0.277533, 1e-6);
  i = wilson95(3, 12);  // one policy's 12 trials in the paper
  EXPECT_NEAR(i.lo, 0.088942, 1e-6);
  EXPECT_NEAR(i.hi, 0.532305, 1e-6);
  i = wilson95(12, 12);
  EXPECT_NEAR(i.lo, 0.757506, 1e-6);
  EXPECT_EQ(i.hi, 1);
}

TEST(StudentT, QuantilesMatchTheTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.3027, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 3), 3.1824, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.2281, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.0423, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.9600, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.025, 10), -2.2281, 1e-4);
}

TEST(Intervals, TForValuesWilsonForSuccessesNoneForOneValue) {
  const std::vector<double> v = {1, 2, 4, 7};  // mean 3.5, s = 2.6458, t(0.975, 3) = 3.1824
  const auto t = interval95(v, false);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->lo, 3.5 - 4.209981, 1e-5);
  EXPECT_NEAR(t->hi, 3.5 + 4.209981, 1e-5);
  EXPECT_EQ(t->method, "t");
  EXPECT_FALSE(interval95(std::vector<double>{5}, false));
  const std::vector<double> binary = {1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1};
  EXPECT_TRUE(all_binary(binary));
  EXPECT_FALSE(all_binary(v));
  const auto w = interval95(binary, true);
  EXPECT_NEAR(w->lo, 0.088942, 1e-6);
  EXPECT_EQ(w->method, "wilson");
}

}  // namespace
}  // namespace laylearn
