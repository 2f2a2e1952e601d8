// The policy gradient of Kohl & Stone (ICRA 2004), as Fidelman & Stone (ISRA 2004) used it for
// ball acquisition. reference/facts.md section 3; the choices the papers leave open are in
// docs/policy-gradient.md.
#pragma once

#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

#include "core/parameter_space.hpp"
#include "core/rng.hpp"
#include "core/seed.hpp"
#include "learn/stateful_learner.hpp"

namespace laylearn {

// How step 5 turns the unit-length adjustment into a move (facts.md section 3, last point).
enum class StepConvention {
  per_increment,  // theta_i += eta * eps_i * A_i / |A|  (the default reading)
  unit,           // theta_i += eta * A_i / |A|          (the literal reading)
};
std::string to_string(StepConvention c);
StepConvention step_convention_from_string(const std::string& s);  // std::invalid_argument

struct PolicyGradientSettings {
  int policies_per_iteration = 8;  // t (Fidelman & Stone, Table II; Kohl & Stone used 15)
  double step_size = 2;            // eta (both papers)
  bool include_base = true;        // the base is one of the t policies (Fidelman & Stone)
  StepConvention step_convention = StepConvention::per_increment;
};

// A perturbation: per dimension -1 (theta_i - eps_i), 0 (theta_i) or +1 (theta_i + eps_i).
using Signs = Eigen::VectorXi;

// Steps 3 and 4: the adjustment A from the signs each policy drew and the score it got.
Eigen::VectorXd policy_gradient_adjustment(std::span<const Signs> signs,
                                           std::span<const double> scores);
// Step 5: the next base policy (inside the bounds).
Policy policy_gradient_step(const ParameterSpace& space, const Policy& base,
                            const Eigen::VectorXd& adjustment,
                            const PolicyGradientSettings& settings);

class PolicyGradient final : public StatefulLearner<PolicyGradient> {
 public:
  // Throws std::invalid_argument on settings the algorithm cannot work with.
  PolicyGradient(ParameterSpace space, PolicyGradientSettings settings, Seed seed);

  std::string name() const override { return "policy_gradient"; }
  std::vector<Candidate> ask() override;
  void tell(std::span<const Evaluated> batch) override;
  Policy recommend() const override { return base_; }
  nlohmann::json settings() const override;

 private:
  // Checkpoints written before 2026-12-23 hold the policy gradient's fields without the header.
  static constexpr bool kHeaderlessStatesAccepted = true;
  friend class StatefulLearner<PolicyGradient>;
  const ParameterSpace& state_space() const { return space_; }
  nlohmann::json state_fields() const;
  void restore_fields(const nlohmann::json& s);
  Candidate candidate(const Signs& s) const;

  ParameterSpace space_;
  PolicyGradientSettings settings_;
  Rng rng_;
  Policy base_;                 // theta
  std::vector<Signs> pending_;  // the signs of the batch asked for and not yet told
};

}  // namespace laylearn
