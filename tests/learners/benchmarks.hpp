// Small noisy objectives with known optima, and a driver that runs a learner's ask/tell loop on
// one, for the learners' tests. Scores are higher-is-better, as everywhere in laylearn.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "core/rng.hpp"
#include "core/seed.hpp"
#include "learn/learner.hpp"

namespace laylearn::testing {

// n dimensions named x0.., every one with the same initial value, increment and bounds.
inline ParameterSpace uniform_space(int n, double initial, double increment, double lower,
                                    double upper) {
  std::vector<Dimension> dims;
  for (int i = 0; i < n; ++i) {
    dims.push_back({"x" + std::to_string(i), "", initial, increment, lower, upper});
  }
  return ParameterSpace(dims);
}

// A noisy objective: the score of a policy given a random stream for its noise.
using Objective = std::function<double(const Policy&, Rng&)>;

// Noisy sphere: -|x - optimum|^2 (distance in increments) plus N(0, noise_sd^2).
struct NoisySphere {
  Policy optimum;
  Eigen::VectorXd increments;
  double noise_sd = 1;
  double truth(const Policy& x) const {
    return -(x - optimum).cwiseQuotient(increments).squaredNorm();
  }
  Objective objective() const {
    return [*this](const Policy& x, Rng& rng) { return truth(x) + rng.normal(0, noise_sd); };
  }
};

// Binary rewards like ball acquisition: a policy's score is the fraction of `trials` Bernoulli
// trials that succeed, with success probability floor + (peak - floor) exp(-d^2 / 2) where d is
// the distance to `optimum` in units of `width` increments.
struct BernoulliBump {
  Policy optimum;
  Eigen::VectorXd increments;
  double width = 6, floor = 0.1, peak = 0.9;
  int trials = 12;
  double probability(const Policy& x) const {
    const double d2 = (x - optimum).cwiseQuotient(increments).squaredNorm() / (width * width);
    return floor + (peak - floor) * std::exp(-0.5 * d2);
  }
  Objective objective() const {
    return [*this](const Policy& x, Rng& rng) {
      const double p = probability(x);
      int hits = 0;
      for (int k = 0; k < trials; ++k) hits += rng.bernoulli(p) ? 1 : 0;
      return static_cast<double>(hits) / trials;
    };
  }
};

// Runs ask/evaluate/tell iterations. Evaluation k draws its noise from seed.child(k), so a run
// continued by another driver with the same counter sees the same noise.
class Driver {
 public:
  Driver(Objective f, Seed seed) : f_(std::move(f)), seed_(seed) {}
  // One iteration; returns what was asked. Fails the test if a policy leaves the bounds.
  std::vector<Candidate> step(Learner& learner, const ParameterSpace& space) {
    auto asked = learner.ask();
    std::vector<Evaluated> told;
    for (const auto& c : asked) {
      EXPECT_TRUE(space.contains(c.values)) << learner.name() << " asked outside the bounds";
      Rng noise(seed_.child(static_cast<std::uint64_t>(evaluations_++)));
      told.push_back({c, f_(c.values, noise)});
    }
    learner.tell(told);
    return asked;
  }
  // Iterates until at least `budget` evaluations were made in all.
  void run_until(Learner& learner, const ParameterSpace& space, int budget) {
    while (evaluations_ < budget) step(learner, space);
  }
  int evaluations() const { return evaluations_; }
  void set_evaluations(int k) { evaluations_ = k; }

 private:
  Objective f_;
  Seed seed_;
  int evaluations_ = 0;
};

// A learner's factory, by name, with a YAML settings text ("{name: cmaes}").
using Factory = std::unique_ptr<Learner> (*)(const ConfigNode&, const ParameterSpace&, Seed);
inline std::unique_ptr<Learner> make(Factory f, const std::string& yaml, const ParameterSpace& s,
                                     Seed seed) {
  return f(ConfigNode::parse(yaml, "test.yaml"), s, seed);
}

}  // namespace laylearn::testing
