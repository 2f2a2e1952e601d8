// Wilson's score interval against values worked by hand from its formula:
// centre = (p + z^2/2n) / (1 + z^2/n), half-width = z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2).
#include <gtest/gtest.h>

#include <vector>

#include <stdexcept>

#include "core/stats.hpp"

namespace laylearn {
namespace {

TEST(WilsonInterval, TwentySixOfAHundred) {
  // p = 0.26, z^2 = 3.8416: centre 0.27876 / 1.038416 = 0.268884, half 0.084837.
  const auto [lo, hi] = wilson_interval(26, 100);
  EXPECT_NEAR(lo, 0.18405, 1e-4);
  EXPECT_NEAR(hi, 0.35371, 1e-4);
}

TEST(WilsonInterval, NoSuccessesStillHasAnUpperBound) {
  // p = 0: the interval is [0, z^2 / (n + z^2)] = [0, 3.8416 / 13.8416].
  const auto [lo, hi] = wilson_interval(0, 10);
  EXPECT_NEAR(lo, 0.0, 1e-12);
  EXPECT_NEAR(hi, 0.277540, 1e-5);
}

TEST(WilsonInterval, AllSuccessesMirrorsNone) {
  const auto [lo, hi] = wilson_interval(10, 10);
  EXPECT_NEAR(lo, 1 - 0.277540, 1e-5);
  EXPECT_NEAR(hi, 1.0, 1e-12);
}

TEST(WilsonInterval, OtherQuantile) {
  // z = 1 (68%), 5 of 20: p = 0.25, centre (0.25 + 0.025) / 1.05 = 0.261905,
  // half = (1/1.05) sqrt(0.009375 + 0.000625) = 0.095238.
  const auto [lo, hi] = wilson_interval(5, 20, 1.0);
  EXPECT_NEAR(lo, 0.166667, 1e-5);
  EXPECT_NEAR(hi, 0.357143, 1e-5);
}

TEST(WilsonInterval, RefusesImpossibleCounts) {
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(-1, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(1, 2, 0.0), std::invalid_argument);
  const auto [lo, hi] = wilson_interval(0, 0);
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 1.0);
}

// Student's t quantiles against the printed tables (e.g. NIST/SEMATECH e-Handbook 1.3.6.7.2).
TEST(StudentTQuantile, MatchesTheTablesAndTheNormalLimit) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.7764451, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.2621572, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.95, 20), 1.7247182, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.025, 9), -2.2621572, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.959964, 1e-5);
  // A non-integer df lies between its integer neighbours (t(0.975): 4.303 at 2, 3.182 at 3).
  EXPECT_LT(student_t_quantile(0.975, 2.5), student_t_quantile(0.975, 2));
  EXPECT_GT(student_t_quantile(0.975, 2.5), student_t_quantile(0.975, 3));
  EXPECT_THROW(student_t_quantile(0.0, 5), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(1.0, 5), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(0.5, 0), std::invalid_argument);
}

// The one z: the normal's 97.5% quantile (1.959963984540054), which the default Wilson uses.
TEST(Stats, OneZForEveryNinetyFivePercentInterval) {
  EXPECT_NEAR(kZ95, student_t_quantile(0.975, 1e12), 1e-9);
  EXPECT_EQ(wilson_interval(7, 20), wilson_interval(7, 20, kZ95));
  EXPECT_NE(wilson_interval(7, 20).first, wilson_interval(7, 20, 1.96).first);
}

// Hand-worked: {1, 2, 3, 4} has mean 2.5, s = 1.290994, t(0.975, 3) = 3.182446, so the half
// width is 3.182446 * 1.290994 / 2 = 2.054260.
TEST(Stats, MeanAndTIntervalAgainstAHandWorkedExample) {
  const std::vector<double> v{1, 2, 3, 4};
  const MeanT95 m = mean_t95(v);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  ASSERT_TRUE(m.ci95.has_value());
  EXPECT_NEAR(m.ci95->first, 2.5 - 2.054260, 1e-6);
  EXPECT_NEAR(m.ci95->second, 2.5 + 2.054260, 1e-6);
  const std::vector<double> one{3};
  EXPECT_FALSE(mean_t95(one).ci95.has_value());
  EXPECT_THROW(mean_t95(std::vector<double>{}), std::invalid_argument);
}

}  // namespace
}  // namespace laylearn
