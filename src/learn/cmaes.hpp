// CMA-ES (Hansen's (mu/mu_w, lambda) evolution strategy with cumulative step-size adaptation
// and rank-one plus rank-mu covariance update; default strategy parameters from Hansen's tutorial
// "The CMA Evolution Strategy: A Tutorial", positive recombination weights).
//
// Coordinates: the strategy works on u = x / increment, so one unit is one increment in every
// dimension and the identity is the natural initial covariance. Bounds: the strategy samples an
// unbounded genotype; the asked policy is its mirror image into the bounds (reflection at each
// bound, periodic), and the update uses the genotype. Why: ranking is unaffected, no penalty
// weight in the task's score units is needed, no sample is wasted, and an optimum on a bound
// (slowdown_factor = 1 in the paper) is reached from both sides of its mirror.
#pragma once

#include <Eigen/Core>

#include <memory>

#include "core/config_node.hpp"
#include "core/rng.hpp"
#include "core/seed.hpp"
#include "learn/stateful_learner.hpp"

namespace laylearn {

struct CmaesSettings {
  int policies_per_iteration = 0;  // lambda; 0 means 4 + floor(3 ln n)
  double sigma0 = 1.0;             // initial step size, in increments
};

class Cmaes final : public StatefulLearner<Cmaes> {
 public:
  Cmaes(const ParameterSpace& space, CmaesSettings settings, Seed seed);

  std::string name() const override { return "cmaes"; }
  std::vector<Candidate> ask() override;
  void tell(std::span<const Evaluated> batch) override;
  Policy recommend() const override { return to_policy(mean_); }  // the mean, not a sample
  nlohmann::json settings() const override;

  double sigma() const { return sigma_; }  // in increments
  int generation() const { return generation_; }

 private:
  friend class StatefulLearner<Cmaes>;
  const ParameterSpace& state_space() const { return space_; }
  nlohmann::json state_fields() const;
  void restore_fields(const nlohmann::json& s);
  Policy to_policy(const Eigen::VectorXd& genotype) const;  // mirror into the bounds, scale back
  void decompose();

  ParameterSpace space_;
  CmaesSettings settings_;
  Rng rng_;
  int n_ = 0, lambda_ = 0, mu_ = 0;
  Eigen::VectorXd weights_;
  double mueff_ = 0, cc_ = 0, cs_ = 0, c1_ = 0, cmu_ = 0, damps_ = 0, chi_n_ = 0;
  Eigen::VectorXd scale_, lo_, hi_;  // increments; bounds in increments
  // The distribution (genotype space, in increments).
  Eigen::VectorXd mean_, ps_, pc_, d_;
  Eigen::MatrixXd c_, b_;
  double sigma_ = 1;
  int generation_ = 0;
  std::vector<Eigen::VectorXd> pending_;  // genotypes of the batch asked for
};

// Keys: name, policies_per_iteration, sigma0.
std::unique_ptr<Learner> make_cmaes(const ConfigNode& node, const ParameterSpace& space, Seed seed);

}  // namespace laylearn
