// Bayesian optimisation with a Gaussian process (gaussian_process.hpp): a Latin-hypercube start,
// then per iteration a batch of t points, each maximising expected improvement (Jones et al.
// 1998) or an upper confidence bound, made a batch by the constant liar (Ginsbourger et al. 2010).
// The recommendation is the evaluated point with the best posterior mean, not the best score.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <optional>

#include "core/config_node.hpp"
#include "core/rng.hpp"
#include "core/seed.hpp"
#include "learn/gaussian_process.hpp"
#include "learn/stateful_learner.hpp"

namespace laylearn {

struct BayesOptSettings {
  int policies_per_iteration = 4;  // batch size t
  int initial_points = 0;          // the initial design (initial policy + LHS); 0: max(t, n+1)
  std::string acquisition = "ei";  // "ei" or "ucb"
  double ucb_beta = 2.0;           // UCB = mean + beta * sd
  std::string liar = "min";        // the lie told for pending points: min, mean or max score
  double noise_sd = -1;            // score units; < 0: fitted by marginal likelihood
  int max_points = 200;            // GP size cap (best half by score + the most recent others)
  int candidates = 1000;           // random candidates per acquisition maximisation
};

class BayesOpt final : public StatefulLearner<BayesOpt> {
 public:
  BayesOpt(const ParameterSpace& space, BayesOptSettings settings, Seed seed);

  std::string name() const override { return "bayes_opt"; }
  std::vector<Candidate> ask() override;
  void tell(std::span<const Evaluated> batch) override;
  Policy recommend() const override { return recommended_; }
  nlohmann::json settings() const override;

  const GpHyper& hyper() const { return hyper_; }

 private:
  friend class StatefulLearner<BayesOpt>;
  const ParameterSpace& state_space() const { return space_; }
  nlohmann::json state_fields() const;
  void restore_fields(const nlohmann::json& s);
  Eigen::VectorXd to_unit(const Policy& p) const;
  Policy from_unit(const Eigen::VectorXd& u) const;
  std::vector<std::size_t> gp_points() const;  // which observations the GP uses
  GaussianProcess fit(const std::vector<std::size_t>& use,
                      const std::vector<Eigen::VectorXd>& extra_x,
                      const std::vector<double>& extra_y) const;
  Eigen::VectorXd maximise_acquisition(const GaussianProcess& gp, double incumbent);

  ParameterSpace space_;
  BayesOptSettings settings_;
  Rng rng_;
  Eigen::VectorXd lo_, width_;
  std::vector<Policy> design_;  // initial design still to ask for
  std::vector<Policy> xs_;      // every evaluated policy
  std::vector<double> ys_;
  std::vector<Policy> pending_;
  std::size_t pending_design_ = 0;  // how many of pending_ came from the initial design
  GpHyper hyper_;
  bool has_hyper_ = false;
  Policy recommended_;
};

// Keys: name, policies_per_iteration, initial_points, acquisition, ucb_beta, liar, noise_sd,
// max_points, candidates.
std::unique_ptr<Learner> make_bayes_opt(const ConfigNode& node, const ParameterSpace& space,
                                        Seed seed);

}  // namespace laylearn
