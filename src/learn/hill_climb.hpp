// Kohl & Stone's hill climbing (AAAI 2004): evaluate neighbours of the current policy, each
// dimension moved by -eps, 0 or +eps as in the policy gradient, and move to the best neighbour
// if it beats the current policy.
#pragma once

#include <memory>

#include "core/config_node.hpp"
#include "core/rng.hpp"
#include "core/seed.hpp"
#include "learn/stateful_learner.hpp"

namespace laylearn {

struct HillClimbSettings {
  int policies_per_iteration = 15;  // t: the current policy and t-1 neighbours (Kohl & Stone)
  // A neighbour moves dimension i by step * increment_i times a sign drawn from {-1, 0, +1}.
  double step = 1.0;
};

class HillClimb final : public StatefulLearner<HillClimb> {
 public:
  HillClimb(const ParameterSpace& space, HillClimbSettings settings, Seed seed);

  std::string name() const override { return "hill_climb"; }
  std::vector<Candidate> ask() override;
  void tell(std::span<const Evaluated> batch) override;
  Policy recommend() const override { return current_; }
  nlohmann::json settings() const override;

 private:
  friend class StatefulLearner<HillClimb>;
  const ParameterSpace& state_space() const { return space_; }
  nlohmann::json state_fields() const;
  void restore_fields(const nlohmann::json& s);
  ParameterSpace space_;
  HillClimbSettings settings_;
  Rng rng_;
  Policy current_;
  std::vector<Policy> pending_;  // pending_[0] is current_, re-evaluated every iteration
};

// Keys: name, policies_per_iteration, step.
std::unique_ptr<Learner> make_hill_climb(const ConfigNode& node, const ParameterSpace& space,
                                         Seed seed);

}  // namespace laylearn
