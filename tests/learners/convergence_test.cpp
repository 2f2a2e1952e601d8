// Every learner on the two noisy benchmarks, with fixed seeds and stated budgets. The thresholds
// are what each method reliably reaches (figures in docs/learners.md); the starting point scores
// far below them, so a learner that does not learn fails.
#include <gtest/gtest.h>

#include <cstdio>

#include "benchmarks.hpp"
#include "learn/bayes_opt.hpp"
#include "learn/cmaes.hpp"
#include "learn/genetic.hpp"
#include "learn/hill_climb.hpp"
#include "learn/nelder_mead.hpp"
#include "learn/random_search.hpp"

namespace laylearn {
namespace {

using testing::Driver;

// Four dimensions, start at 0, optimum at 5 increments in each (distance 10 increments).
struct SphereCase {
  ParameterSpace space = testing::uniform_space(4, 0, 1, -20, 20);
  testing::NoisySphere f{Policy::Constant(4, 5.0), Eigen::VectorXd::Ones(4), 1.0};
};

// Five dimensions like ball acquisition, 12 binary trials per policy; the optimum of x0 lies
// beyond its upper bound (as slowdown_factor's does), the others 4 increments from the start.
// The start succeeds with p = 0.33; the best policy in the bounds with p = 0.886.
struct BernoulliCase {
  ParameterSpace space = ParameterSpace({{"x0", "", 0, 1, -10, 5},
                                         {"x1", "", 0, 1, -10, 10},
                                         {"x2", "", 0, 1, -10, 10},
                                         {"x3", "", 0, 1, -10, 10},
                                         {"x4", "", 0, 1, -10, 10}});
  testing::BernoulliBump f{(Policy(5) << 6, 4, -4, 4, -4).finished(), Eigen::VectorXd::Ones(5)};
};

double sphere_distance(testing::Factory make, const std::string& yaml, std::uint64_t seed,
                       int budget) {
  SphereCase c;
  auto l = testing::make(make, yaml, c.space, Seed(seed));
  Driver d(c.f.objective(), Seed(seed + 100));
  d.run_until(*l, c.space, budget);
  return (l->recommend() - c.f.optimum).norm();
}

double bernoulli_success(testing::Factory make, const std::string& yaml, std::uint64_t seed,
                         int budget) {
  BernoulliCase c;
  auto l = testing::make(make, yaml, c.space, Seed(seed));
  Driver d(c.f.objective(), Seed(seed + 100));
  d.run_until(*l, c.space, budget);
  return c.f.probability(l->recommend());
}

struct Expectation {
  std::string name;
  testing::Factory make;
  std::string yaml;
  int sphere_budget;
  double sphere_distance;  // at most, in increments (start: 10)
  int bernoulli_budget;    // policies of 12 trials
  double bernoulli_p;      // at least (start: 0.33, best: 0.886)
};
std::ostream& operator<<(std::ostream& os, const Expectation& e) { return os << e.name; }

class Converges : public ::testing::TestWithParam<Expectation> {};

TEST_P(Converges, OnTheNoisySphere) {
  const auto& e = GetParam();
  for (std::uint64_t seed : {1, 2, 3}) {
    const double dist = sphere_distance(e.make, e.yaml, seed, e.sphere_budget);
    EXPECT_LE(dist, e.sphere_distance) << "seed " << seed;
  }
}

// Not under the sanitize preset for bayes_opt (CMakePresets.json): there it took 49 s, the longest
// test, and it runs the same Gaussian-process code as OnTheNoisySphere/bayes_opt on more points.
TEST_P(Converges, OnBinaryRewards) {
  const auto& e = GetParam();
  for (std::uint64_t seed : {1, 2, 3}) {
    const double p = bernoulli_success(e.make, e.yaml, seed, e.bernoulli_budget);
    EXPECT_GE(p, e.bernoulli_p) << "seed " << seed;
  }
}

// Budgets in policy evaluations (each of 12 trials on the binary benchmark: 64 is the paper's
// 768 acquisition trials). Measured with seeds 1-3 (docs/learners.md): random_search 4.4-6.5 /
// 0.51-0.64, hill_climb 1.0-1.7 / 0.55-0.75, nelder_mead 0.48-0.68 / 0.53-0.80, genetic
// 0.72-0.93 / 0.67-0.78, cmaes 0.41-0.47 / 0.82-0.85, bayes_opt (64 and 96) 0.40-0.66 / 0.80-0.87.
const Expectation kExpectations[] = {
    {"random_search", make_random_search, "{name: random_search, policies_per_iteration: 8}", 400,
     7.5, 400, 0.45},
    {"hill_climb", make_hill_climb, "{name: hill_climb, policies_per_iteration: 8}", 400, 2.0, 400,
     0.5},
    {"nelder_mead", make_nelder_mead, "{name: nelder_mead}", 400, 1.0, 400, 0.5},
    {"genetic", make_genetic, "{name: genetic, policies_per_iteration: 8}", 400, 1.5, 400, 0.6},
    {"cmaes", make_cmaes, "{name: cmaes, policies_per_iteration: 8}", 400, 0.75, 400, 0.8},
    {"bayes_opt", make_bayes_opt, "{name: bayes_opt, policies_per_iteration: 8, candidates: 250}",
     64, 0.8, 96, 0.75},
};

// Prints the table of docs/learners.md (seeds 1-6, each learner's budgets, and the paper's
// budget of 64 policies on the binary benchmark). Not run by default; run it with
//   learners_tests --gtest_also_run_disabled_tests --gtest_filter='*DISABLED_PrintFigures*'
TEST_P(Converges, DISABLED_PrintFigures) {
  const auto& e = GetParam();
  std::printf("%-14s sphere @%d:", e.name.c_str(), e.sphere_budget);
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    std::printf(" %.2f", sphere_distance(e.make, e.yaml, seed, e.sphere_budget));
  }
  for (int budget : {64, e.bernoulli_budget}) {
    std::printf(" | binary @%d:", budget);
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      std::printf(" %.3f", bernoulli_success(e.make, e.yaml, seed, budget));
    }
  }
  std::printf("\n");
}

INSTANTIATE_TEST_SUITE_P(Learners, Converges, ::testing::ValuesIn(kExpectations),
                         [](const auto& p) { return p.param.name; });

}  // namespace
}  // namespace laylearn
