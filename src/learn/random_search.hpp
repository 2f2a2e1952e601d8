// Random search: uniform samples within the bounds, the floor every other learner must beat.
#pragma once

#include <memory>

#include "core/config_node.hpp"
#include "core/rng.hpp"
#include "core/seed.hpp"
#include "learn/stateful_learner.hpp"

namespace laylearn {

struct RandomSearchSettings {
  int policies_per_iteration = 15;  // Kohl & Stone's t for the gait
  // Re-evaluate the best point each iteration (as the batch's first policy) and rank it by the
  // mean of its scores, so one lucky score does not stay the recommendation forever.
  bool reevaluate_best = false;
};

class RandomSearch final : public StatefulLearner<RandomSearch> {
 public:
  RandomSearch(const ParameterSpace& space, RandomSearchSettings settings, Seed seed);

  std::string name() const override { return "random_search"; }
  std::vector<Candidate> ask() override;
  void tell(std::span<const Evaluated> batch) override;
  Policy recommend() const override;
  nlohmann::json settings() const override;

 private:
  friend class StatefulLearner<RandomSearch>;
  const ParameterSpace& state_space() const { return space_; }
  nlohmann::json state_fields() const;
  void restore_fields(const nlohmann::json& s);
  ParameterSpace space_;
  RandomSearchSettings settings_;
  Rng rng_;
  std::vector<Policy> pending_;
  bool pending_has_best_ = false;  // the first pending policy is a re-evaluation of best_
  bool has_best_ = false;
  Policy best_;
  double best_sum_ = 0;  // sum and count of best_'s scores
  int best_count_ = 0;
  int iteration_ = 0;
};

// Keys: name, policies_per_iteration, reevaluate_best.
std::unique_ptr<Learner> make_random_search(const ConfigNode& node, const ParameterSpace& space,
                                            Seed seed);

}  // namespace laylearn
