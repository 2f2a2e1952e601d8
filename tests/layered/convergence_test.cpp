// The policy gradient on the benchmark tasks, driven directly (learner, evaluator, task), for
// fixed seeds. The thresholds were measured for these seeds and hold with a margin.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/evaluator.hpp"
#include "learn/policy_gradient.hpp"
#include "tasks/benchmark_tasks.hpp"

namespace laylearn {
namespace {

// One learning iteration: ask, evaluate with the run's seeding scheme, tell.
void iterate(Learner& learner, Evaluator& ev, int trials, Seed layer, std::uint64_t i) {
  const auto batch = learner.ask();
  std::vector<EvalJob> jobs;
  for (std::size_t p = 0; p < batch.size(); ++p)
    jobs.push_back({batch[p].values, trials, layer.child(i).child(p)});
  const auto results = ev.evaluate(jobs, nullptr);
  std::vector<Evaluated> told;
  for (std::size_t p = 0; p < batch.size(); ++p) told.push_back({batch[p], results[p].score});
  learner.tell(told);
}

TEST(Convergence, PolicyGradientReachesTheQuadraticsOptimum) {
  // Three parameters start 6.16 from the optimum (3, -2, 5); each step moves the base by
  // eta * eps = 1. Noise sd 2 per trial, 3 trials per policy, t = 15 (Kohl & Stone's setting).
  const ParameterSpace space(
      {{"x", "", 0, 0.5, -10, 10}, {"y", "", 0, 0.5, -10, 10}, {"z", "", 0, 0.5, -10, 10}});
  const Policy optimum = Eigen::Vector3d(3, -2, 5);
  NoisyQuadratic task(space, optimum, Eigen::Vector3d::Ones(), 2.0, {});
  ThreadEvaluator ev(task, 2);
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    PolicyGradientSettings s;
    s.policies_per_iteration = 15;
    s.include_base = false;
    PolicyGradient pg(space, s, Seed(seed).child("learner"));
    int first_within_1 = -1;
    double worst_late = 0, sum_late = 0;
    for (std::uint64_t i = 0; i < 25; ++i) {
      iterate(pg, ev, 3, Seed(seed), i);
      const double d = (pg.recommend() - optimum).norm();
      if (first_within_1 < 0 && d < 1.0) first_within_1 = static_cast<int>(i) + 1;
      if (i >= 9) {
        worst_late = std::max(worst_late, d);
        sum_late += d;
      }
    }
    // Within 1.0 of the optimum after at most 7 iterations (6 steps of 1 cover the 6.16) ...
    EXPECT_GT(first_within_1, 0) << "seed " << seed;
    EXPECT_LE(first_within_1, 7) << "seed " << seed;
    // ... and from the 10th on it wanders around it, never more than two steps away, on
    // average less than one.
    EXPECT_LT(worst_late, 2.0) << "seed " << seed;
    EXPECT_LT(sum_late / 15, 1.0) << "seed " << seed;
  }
}

TEST(Convergence, PolicyGradientRaisesTheBernoulliSuccessRateSignificantly) {
  // Shaped like ball acquisition (configs/bernoulli.yaml): 12 binary trials per policy, t = 8
  // with the base, eta = 2; p(initial) = 0.27.
  const ParameterSpace space({{"slowdown_dist", "mm", 200, 10, 50, 500},
                              {"slowdown_factor", "", 0.8, 0.05, 0, 1},
                              {"capture_angle", "deg", 15, 5, 0, 90},
                              {"capture_dist", "mm", 110, 10, 50, 300},
                              {"turn_cutoff", "deg", 90, 10, 0, 180}});
  Policy optimum(5), width(5);
  optimum << 193, 1, 32, 155, 80;
  width << 50, 0.3, 20, 42, 20;
  BernoulliTask task(space, optimum, width, 0.05, 0.85, {});
  ThreadEvaluator ev(task, 2);
  const double p0 = task.success_probability(space.initial());
  EXPECT_NEAR(p0, 0.27, 0.01);
  for (std::uint64_t seed : {1, 2, 3}) {
    PolicyGradient pg(space, {}, Seed(seed).child("learner"));
    for (std::uint64_t i = 0; i < 20; ++i) iterate(pg, ev, 12, Seed(seed), i);
    // Measured as the paper did: many fresh trials of the initial and the learned policy.
    const EvalJob before{space.initial(), 500, Seed(seed).child("before")};
    const EvalJob after{pg.recommend(), 500, Seed(seed).child("after")};
    const auto r = ev.evaluate(std::vector<EvalJob>{before, after}, nullptr);
    const double pooled = (r[0].score + r[1].score) / 2;
    const double z = (r[1].score - r[0].score) / std::sqrt(pooled * (1 - pooled) * 2.0 / 500);
    EXPECT_GT(z, 5) << "seed " << seed << ": " << r[0].score << " -> " << r[1].score;
    EXPECT_GT(task.success_probability(pg.recommend()), 0.45) << "seed " << seed;
  }
}

}  // namespace
}  // namespace laylearn
