// The downhill simplex (Nelder & Mead 1965, "amoeba"), in ask/tell form, maximising the score.
// Each step of the method is one asked batch (docs/learners.md):
//   start:    the n+1 vertices of the initial simplex
//   reflect:  the reflected point, plus fresh evaluations of the best `reevaluate` vertices
//   expand / contract (outside or inside): the one trial point
//   shrink / restart: the n moved (or rebuilt) vertices
// A vertex's value is the mean of all its scores, so re-evaluation pulls a lucky vertex back.
#pragma once

#include <memory>

#include "core/config_node.hpp"
#include "core/seed.hpp"
#include "learn/stateful_learner.hpp"

namespace laylearn {

struct NelderMeadSettings {
  double initial_step = 2.0;   // vertex i of the first simplex: initial + initial_step*eps_i*e_i
  int reevaluate = 1;          // best vertices re-scored with every reflection
  double restart_below = 0.1;  // rebuild the simplex around the best vertex when every vertex
                               // lies within this many increments of it (0: never)
  // Nelder & Mead's coefficients, Lagarias et al. (1998) standard values.
  double reflection = 1.0, expansion = 2.0, contraction = 0.5, shrink = 0.5;
};

class NelderMead final : public StatefulLearner<NelderMead> {
 public:
  NelderMead(const ParameterSpace& space, NelderMeadSettings settings, Seed seed);

  std::string name() const override { return "nelder_mead"; }
  std::vector<Candidate> ask() override;
  void tell(std::span<const Evaluated> batch) override;
  Policy recommend() const override;
  nlohmann::json settings() const override;

 private:
  friend class StatefulLearner<NelderMead>;
  const ParameterSpace& state_space() const { return space_; }
  nlohmann::json state_fields() const;
  void restore_fields(const nlohmann::json& s);
  enum class Phase { start, reflect, expand, contract_out, contract_in, rebuild };
  double value(std::size_t v) const { return sums_[v] / counts_[v]; }
  std::vector<std::size_t> ranking() const;  // vertex indices, best first
  void replace_worst(const Policy& p, double score);
  void begin_shrink();
  void maybe_restart();
  void rebuild_around(std::size_t best);
  Policy along(double coefficient, const Policy& from) const;  // clamp(c + k (from - c))

  ParameterSpace space_;
  NelderMeadSettings settings_;
  std::vector<Policy> vertices_;
  std::vector<double> sums_;
  std::vector<int> counts_;
  Phase phase_ = Phase::start;
  std::size_t worst_ = 0;        // the vertex the current step tries to replace
  Policy centroid_, reflected_;  // of the current step
  double reflected_score_ = 0;
  std::vector<Policy> pending_;
  std::vector<std::size_t> pending_vertices_;  // vertex each pending policy (re)scores, if any
  std::vector<std::size_t> rebuild_;           // vertices a rebuild batch replaces
};

// Keys: name, initial_step, reevaluate, restart_below, reflection, expansion, contraction,
// shrink.
std::unique_ptr<Learner> make_nelder_mead(const ConfigNode& node, const ParameterSpace& space,
                                          Seed seed);

}  // namespace laylearn
