// A plain generational genetic algorithm on real-valued policies: tournament selection,
// crossover (uniform or blend), gaussian mutation scaled by the increments, optional elitism.
#pragma once

#include <memory>

#include "core/config_node.hpp"
#include "core/rng.hpp"
#include "core/seed.hpp"
#include "learn/stateful_learner.hpp"

namespace laylearn {

struct GeneticSettings {
  int policies_per_iteration = 15;    // the population size t
  int tournament_size = 2;            // binary tournament (Goldberg & Deb 1991)
  std::string crossover = "uniform";  // "uniform" or "blend" (BLX-alpha)
  double crossover_rate = 0.9;
  double blend_alpha = 0.5;     // Eshelman & Schaffer (1993)
  double mutation_rate = -1;    // per gene; -1 means 1/n (Baeck 1993)
  double mutation_scale = 1.0;  // mutation sd = mutation_scale * increment
  int elitism = 1;  // best individuals copied (and re-evaluated) into the next generation
  double initial_spread = 1.0;  // first generation: initial policy plus N(0, (spread*eps)^2)
};

class Genetic final : public StatefulLearner<Genetic> {
 public:
  Genetic(const ParameterSpace& space, GeneticSettings settings, Seed seed);

  std::string name() const override { return "genetic"; }
  std::vector<Candidate> ask() override;
  void tell(std::span<const Evaluated> batch) override;
  Policy recommend() const override { return best_; }
  nlohmann::json settings() const override;

 private:
  friend class StatefulLearner<Genetic>;
  const ParameterSpace& state_space() const { return space_; }
  nlohmann::json state_fields() const;
  void restore_fields(const nlohmann::json& s);
  std::size_t tournament(const std::vector<double>& scores);
  Policy mutate(Policy p);

  ParameterSpace space_;
  GeneticSettings settings_;
  Rng rng_;
  std::vector<Policy> population_;  // the generation to evaluate next
  std::vector<std::string> roles_;  // how each member was made, for the logs
  Policy best_;                     // best of the last evaluated generation
  bool asked_ = false;
};

// Keys: name, policies_per_iteration, tournament_size, crossover, crossover_rate, blend_alpha,
// mutation_rate, mutation_scale, elitism, initial_spread.
std::unique_ptr<Learner> make_genetic(const ConfigNode& node, const ParameterSpace& space,
                                      Seed seed);

}  // namespace laylearn
