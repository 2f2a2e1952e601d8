#include <gtest/gtest.h>

#include <cmath>

#include "benchmarks.hpp"
#include "learn/bayes_opt.hpp"
#include "learn/gaussian_process.hpp"

namespace laylearn {
namespace {

TEST(GaussianProcess, InterpolatesNoiseFreeDataAndIsUnsureFarFromIt) {
  Eigen::MatrixXd x(6, 1);
  Eigen::VectorXd y(6);
  for (int i = 0; i < 6; ++i) {
    x(i, 0) = 0.1 * i;
    y[i] = std::sin(6 * x(i, 0));
  }
  const GaussianProcess gp(x, y, {0.3, 1.0, 1e-8});
  double m = 0, v = 0;
  for (int i = 0; i < 6; ++i) {
    gp.predict(x.row(i).transpose(), m, v);
    EXPECT_NEAR(m, y[i], 1e-4);
    EXPECT_LT(v, 1e-4);
  }
  // Far from every point the variance returns to the signal variance (times the targets' var).
  const double sd = GaussianProcess::target_sd(y);
  gp.predict(Eigen::VectorXd::Constant(1, 5.0), m, v);
  EXPECT_NEAR(v, sd * sd, 1e-6);
  EXPECT_NEAR(m, y.mean(), 1e-6);
}

TEST(GaussianProcess, MarginalLikelihoodFindsMoreNoiseInNoisierData) {
  Rng rng(Seed(4));
  Eigen::MatrixXd x(40, 2);
  Eigen::VectorXd clean(40), noisy(40);
  for (int i = 0; i < 40; ++i) {
    x(i, 0) = rng.uniform01();
    x(i, 1) = rng.uniform01();
    clean[i] = std::sin(4 * x(i, 0)) + x(i, 1);
    noisy[i] = clean[i] + rng.normal(0, 0.3);
  }
  const GpHyper hc = GaussianProcess::fit_hyper(x, clean, std::nullopt);
  const GpHyper hn = GaussianProcess::fit_hyper(x, noisy, std::nullopt);
  EXPECT_LT(hc.noise_var / hc.signal_var, 0.01);
  EXPECT_GT(hn.noise_var / hn.signal_var, 0.05);
}

TEST(BayesOpt, RecommendsTheBestPosteriorMeanNotTheBestNoisyScore) {
  // One dimension, a 20-point initial design, scores -4 (x - 0.5)^2 plus N(0, 0.3^2).
  const ParameterSpace space({{"x", "", 0.05, 0.05, 0, 1}});
  auto l = testing::make(make_bayes_opt, "{name: bayes_opt, policies_per_iteration: 20}", space,
                         Seed(3));
  auto* bo = dynamic_cast<BayesOpt*>(l.get());
  const auto asked = l->ask();
  ASSERT_EQ(asked.size(), 20u);
  Rng noise(Seed(11));
  std::vector<Evaluated> told;
  Eigen::MatrixXd x(20, 1);
  Eigen::VectorXd y(20);
  std::size_t best_score = 0;
  for (std::size_t k = 0; k < asked.size(); ++k) {
    const double v = asked[k].values[0];
    told.push_back({asked[k], -4 * (v - 0.5) * (v - 0.5) + noise.normal(0, 0.3)});
    x(static_cast<Eigen::Index>(k), 0) = v;  // the unit cube is [0, 1] here
    y[static_cast<Eigen::Index>(k)] = told.back().score;
    if (told[k].score > told[best_score].score) best_score = k;
  }
  l->tell(told);
  const GaussianProcess gp(x, y, bo->hyper());
  std::size_t best_mean = 0;
  for (Eigen::Index k = 0; k < 20; ++k) {
    if (gp.mean(x.row(k).transpose()) >
        gp.mean(x.row(static_cast<Eigen::Index>(best_mean)).transpose())) {
      best_mean = static_cast<std::size_t>(k);
    }
  }
  EXPECT_EQ(l->recommend(), asked[best_mean].values);
  // With these seeds the luckiest score lies farther from the optimum than the recommendation.
  EXPECT_LT(std::abs(l->recommend()[0] - 0.5), std::abs(asked[best_score].values[0] - 0.5));
  EXPECT_NE(best_mean, best_score);
}

TEST(BayesOpt, ConstantLiarSpreadsABatch) {
  const ParameterSpace space = testing::uniform_space(2, 0, 1, -5, 5);
  auto l =
      testing::make(make_bayes_opt, "{name: bayes_opt, policies_per_iteration: 6, candidates: 300}",
                    space, Seed(2));
  testing::NoisySphere f{Policy::Constant(2, 1.0), Eigen::VectorXd::Ones(2), 0.1};
  testing::Driver d(f.objective(), Seed(1));
  d.step(*l, space);  // the initial design
  const auto batch = d.step(*l, space);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT((batch[i].values - batch[j].values).norm(), 0.05) << i << " and " << j;
    }
  }
}

}  // namespace
}  // namespace laylearn

namespace laylearn {
namespace {

TEST(BayesOpt, AskingAgainBeforeTellingGivesTheSameBatch) {
  const ParameterSpace space = testing::uniform_space(2, 0, 1, -5, 5);
  auto l =
      testing::make(make_bayes_opt, "{name: bayes_opt, policies_per_iteration: 3, candidates: 50}",
                    space, Seed(2));
  const auto design = l->ask();
  const auto again = l->ask();
  ASSERT_EQ(again.size(), design.size());
  for (std::size_t k = 0; k < design.size(); ++k) EXPECT_EQ(again[k].values, design[k].values);
  std::vector<Evaluated> told;
  for (const auto& c : again) told.push_back({c, -c.values.squaredNorm()});
  l->tell(told);
  const auto chosen = l->ask(), chosen_again = l->ask();
  for (std::size_t k = 0; k < chosen.size(); ++k)
    EXPECT_EQ(chosen_again[k].values, chosen[k].values);
}

}  // namespace
}  // namespace laylearn

namespace laylearn {
namespace {

TEST(BayesOpt, KeepsAskingWithinTheBoundsWhenEveryScoreIsZero) {
  // Early in ball acquisition every policy may capture nothing: the GP sees constant data.
  const ParameterSpace space = testing::uniform_space(3, 0, 1, -5, 5);
  auto l =
      testing::make(make_bayes_opt, "{name: bayes_opt, policies_per_iteration: 4, candidates: 50}",
                    space, Seed(6));
  testing::Driver d([](const Policy&, Rng&) { return 0.0; }, Seed(1));
  for (int it = 0; it < 4; ++it) {
    for (const auto& c : d.step(*l, space)) EXPECT_TRUE(space.contains(c.values));
  }
  EXPECT_TRUE(space.contains(l->recommend()));
}

}  // namespace
}  // namespace laylearn
