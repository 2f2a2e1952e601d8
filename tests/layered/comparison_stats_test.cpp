#include "compare/comparison_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace laylearn {
namespace {

TEST(StudentT975, MatchesTheTabulatedQuantiles) {
  // Two-sided 95% critical values of Student's t (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2).
  EXPECT_NEAR(student_t_975(1), 12.7062047, 1e-6);
  EXPECT_NEAR(student_t_975(2), 4.30265273, 1e-7);
  EXPECT_NEAR(student_t_975(4), 2.77644511, 1e-7);
  EXPECT_NEAR(student_t_975(9), 2.26215716, 1e-7);
  EXPECT_NEAR(student_t_975(30), 2.04227246, 1e-7);
  EXPECT_NEAR(student_t_975(1000), 1.96233908, 1e-7);
  EXPECT_THROW(student_t_975(0), std::invalid_argument);
}

TEST(MeanCi95, IsTheTIntervalOfTheMean) {
  // mean 2, sd 1, n 3: half width t(2) / sqrt(3).
  const std::vector<double> v = {1, 2, 3};
  const MeanInterval m = mean_ci95(v);
  EXPECT_DOUBLE_EQ(m.mean, 2);
  ASSERT_TRUE(m.ci95);
  EXPECT_NEAR(m.ci95->lo, 2 - 4.30265273 / std::sqrt(3.0), 1e-7);
  EXPECT_NEAR(m.ci95->hi, 2 + 4.30265273 / std::sqrt(3.0), 1e-7);
}

TEST(MeanCi95, OneValueHasNoInterval) {
  const std::vector<double> v = {0.4};
  const MeanInterval m = mean_ci95(v);
  EXPECT_DOUBLE_EQ(m.mean, 0.4);
  EXPECT_FALSE(m.ci95);
}

std::vector<std::vector<CurveSample>> two_runs() {
  return {{{0, 0, 0, 0.2}, {1, 10, 100, 0.5}, {2, 20, 200, 0.6}},
          {{0, 0, 0, 0.4}, {1, 15, 90, 0.8}}};
}

TEST(MeanStepCurve, HoldsEachRunsRecommendationUntilItsNextPoint) {
  const auto runs = two_runs();
  const auto c = mean_step_curve(runs, CurveAxis::trials);
  ASSERT_EQ(c.size(), 4u);
  const double x[] = {0, 10, 15, 20}, mean[] = {0.3, 0.45, 0.65, 0.7};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(c[i].x, x[i]);
    EXPECT_NEAR(c[i].mean, mean[i], 1e-12);
    ASSERT_TRUE(c[i].ci95);
  }
  // At 15 trials: scores 0.5 and 0.8, sd 0.3/sqrt(2), half width t(1) * 0.3 / 2.
  EXPECT_NEAR(c[2].ci95->hi - c[2].mean, 12.7062047 * 0.15, 1e-6);
}

TEST(MeanStepCurve, OnRobotTimeOrdersByTheRunsOwnSeconds) {
  const auto runs = two_runs();
  const auto c = mean_step_curve(runs, CurveAxis::robot_seconds);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[1].x, 90);
  EXPECT_NEAR(c[1].mean, 0.5, 1e-12);  // (0.2 + 0.8) / 2: run B moved first in robot time
  EXPECT_NEAR(c[2].mean, 0.65, 1e-12);
}

TEST(FirstReach, IsTheFirstPointAtOrAboveTheLevel) {
  const auto runs = two_runs();
  const auto c = mean_step_curve(runs, CurveAxis::trials);
  EXPECT_EQ(first_reach(std::span<const MeanCurvePoint>(c), 0.65), 15.0);
  EXPECT_EQ(first_reach(std::span<const MeanCurvePoint>(c), 0.3), 0.0);
  EXPECT_FALSE(first_reach(std::span<const MeanCurvePoint>(c), 0.71));
  const auto p = first_reach(std::span<const CurveSample>(runs[0]), 0.55);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->trials, 20);
  EXPECT_EQ(p->iteration, 2);
  EXPECT_FALSE(first_reach(std::span<const CurveSample>(runs[1]), 0.81));
}

TEST(MeanStepCurve, RefusesARunNotStartingAtZero) {
  const std::vector<std::vector<CurveSample>> runs = {{{1, 5, 5, 0.1}}};
  EXPECT_THROW(mean_step_curve(runs, CurveAxis::trials), std::invalid_argument);
}

}  // namespace
}  // namespace laylearn
