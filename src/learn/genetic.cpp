#include "learn/genetic.hpp"

#include <algorithm>
#include <numeric>

#include "learn/learner_settings.hpp"
#include "learn/learner_state.hpp"

namespace laylearn {

Genetic::Genetic(const ParameterSpace& space, GeneticSettings settings, Seed seed)
    : space_(space), settings_(settings), rng_(seed), best_(space.initial()) {
  if (settings_.mutation_rate < 0)
    settings_.mutation_rate = 1.0 / static_cast<double>(space.size());
  const Policy x0 = space.initial();
  const Eigen::VectorXd sd = settings_.initial_spread * space.increments();
  population_.push_back(x0);
  roles_.push_back("initial");
  while (static_cast<int>(population_.size()) < settings_.policies_per_iteration) {
    Policy p = x0;
    for (Eigen::Index i = 0; i < p.size(); ++i) p[i] += sd[i] * rng_.normal();
    population_.push_back(space.clamp(p));
    roles_.push_back("random");
  }
}

std::vector<Candidate> Genetic::ask() {
  asked_ = true;
  std::vector<Candidate> out;
  for (std::size_t k = 0; k < population_.size(); ++k) {
    out.push_back(make_candidate(population_[k], roles_[k]));
  }
  return out;
}

std::size_t Genetic::tournament(const std::vector<double>& scores) {
  std::size_t best = rng_.below(scores.size());
  for (int k = 1; k < settings_.tournament_size; ++k) {
    const std::size_t c = rng_.below(scores.size());
    if (scores[c] > scores[best]) best = c;
  }
  return best;
}

Policy Genetic::mutate(Policy p) {
  const Eigen::VectorXd eps = space_.increments();
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (rng_.bernoulli(settings_.mutation_rate)) {
      p[i] += settings_.mutation_scale * eps[i] * rng_.normal();
    }
  }
  return space_.clamp(p);
}

void Genetic::tell(std::span<const Evaluated> batch) {
  if (!asked_) throw std::invalid_argument(name() + ": tell() without a batch asked for");
  const auto scores = told_scores(batch, population_.size(), name());
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  best_ = population_[order.front()];

  // Elites are copied unchanged and evaluated again with the next generation: their old
  // (possibly lucky) score is forgotten, so noise cannot keep a poor policy alive.
  std::vector<Policy> next;
  std::vector<std::string> roles;
  const auto n_elite =
      std::min<std::size_t>(static_cast<std::size_t>(settings_.elitism), order.size());
  for (std::size_t k = 0; k < n_elite; ++k) {
    next.push_back(population_[order[k]]);
    roles.push_back("elite");
  }
  while (next.size() < population_.size()) {
    const Policy& a = population_[tournament(scores)];
    const Policy& b = population_[tournament(scores)];
    Policy child = a;
    if (rng_.bernoulli(settings_.crossover_rate)) {
      for (Eigen::Index i = 0; i < child.size(); ++i) {
        if (settings_.crossover == "uniform") {
          child[i] = rng_.bernoulli(0.5) ? a[i] : b[i];
        } else {  // BLX-alpha: uniform on the parents' interval widened by alpha on each side
          const double lo = std::min(a[i], b[i]), hi = std::max(a[i], b[i]);
          const double w = settings_.blend_alpha * (hi - lo);
          child[i] = rng_.uniform(lo - w, hi + w);
        }
      }
    }
    next.push_back(mutate(child));
    roles.push_back("offspring");
  }
  population_ = std::move(next);
  roles_ = std::move(roles);
  asked_ = false;
}

nlohmann::json Genetic::settings() const {
  return {{"policies_per_iteration", settings_.policies_per_iteration},
          {"tournament_size", settings_.tournament_size},
          {"crossover", settings_.crossover},
          {"crossover_rate", settings_.crossover_rate},
          {"blend_alpha", settings_.blend_alpha},
          {"mutation_rate", settings_.mutation_rate},
          {"mutation_scale", settings_.mutation_scale},
          {"elitism", settings_.elitism},
          {"initial_spread", settings_.initial_spread}};
}

nlohmann::json Genetic::state_fields() const {
  nlohmann::json s;
  s["rng"] = rng_.save();
  s["population"] = policies_to_json(population_);
  s["roles"] = roles_;
  s["best"] = vector_to_json(best_);
  s["asked"] = asked_;
  return s;
}

void Genetic::restore_fields(const nlohmann::json& s) {
  // Read and checked, then assigned; a throw midway is undone by StatefulLearner::restore.
  const auto n = static_cast<Eigen::Index>(space_.size());
  Rng rng = rng_from_state(s);
  auto population = policies_from_json(state_at(s, "population"), n, "population");
  auto roles = state_field<std::vector<std::string>>(s, "roles");
  if (static_cast<int>(population.size()) != settings_.policies_per_iteration ||
      roles.size() != population.size()) {
    throw std::invalid_argument("learner state: genetic population of the wrong size");
  }
  Policy best = vector_from_json(state_at(s, "best"), n, "best");
  rng_ = rng;
  population_ = std::move(population);
  roles_ = std::move(roles);
  best_ = best;
  asked_ = state_field<bool>(s, "asked");
}

std::unique_ptr<Learner> make_genetic(const ConfigNode& node, const ParameterSpace& space,
                                      Seed seed) {
  node.check_keys({"name", "policies_per_iteration", "tournament_size", "crossover",
                   "crossover_rate", "blend_alpha", "mutation_rate", "mutation_scale", "elitism",
                   "initial_spread"});
  GeneticSettings s;
  s.policies_per_iteration =
      setting_count(node, "policies_per_iteration", s.policies_per_iteration, 2);
  s.tournament_size = setting_count(node, "tournament_size", s.tournament_size, 1);
  s.crossover = setting_choice(node, "crossover", s.crossover, {"uniform", "blend"});
  s.crossover_rate = setting_number(node, "crossover_rate", s.crossover_rate, 0, 1);
  s.blend_alpha = setting_number(node, "blend_alpha", s.blend_alpha, 0, 10);
  if (node.has("mutation_rate")) s.mutation_rate = setting_number(node, "mutation_rate", 0, 0, 1);
  s.mutation_scale = setting_number(node, "mutation_scale", s.mutation_scale, 0, 1000, true);
  s.elitism = setting_count(node, "elitism", s.elitism, 0);
  if (s.elitism >= s.policies_per_iteration) {
    node.at("elitism").fail("fewer elites than policies_per_iteration (" +
                            std::to_string(s.policies_per_iteration) + ")");
  }
  s.initial_spread = setting_number(node, "initial_spread", s.initial_spread, 0, 1000);
  return std::make_unique<Genetic>(space, s, seed);
}

}  // namespace laylearn
