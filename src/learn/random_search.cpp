#include "learn/random_search.hpp"

#include "learn/learner_settings.hpp"
#include "learn/learner_state.hpp"

namespace laylearn {

RandomSearch::RandomSearch(const ParameterSpace& space, RandomSearchSettings settings, Seed seed)
    : space_(space), settings_(settings), rng_(seed), best_(space.initial()) {}

std::vector<Candidate> RandomSearch::ask() {
  pending_.clear();
  pending_has_best_ = settings_.reevaluate_best && has_best_;
  if (pending_has_best_) pending_.push_back(best_);
  // The first batch holds the initial policy, so the floor starts where the others start.
  if (iteration_ == 0) pending_.push_back(space_.initial());
  const Eigen::VectorXd lo = space_.lower(), hi = space_.upper();
  while (static_cast<int>(pending_.size()) < settings_.policies_per_iteration) {
    Policy p(lo.size());
    for (Eigen::Index i = 0; i < p.size(); ++i) p[i] = rng_.uniform(lo[i], hi[i]);
    pending_.push_back(p);
  }
  std::vector<Candidate> out;
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    out.push_back(make_candidate(pending_[k], k == 0 && pending_has_best_ ? "best" : "uniform"));
  }
  return out;
}

void RandomSearch::tell(std::span<const Evaluated> batch) {
  const auto scores = told_scores(batch, pending_.size(), name());
  std::size_t first_new = 0;
  if (pending_has_best_) {
    best_sum_ += scores[0];
    best_count_ += 1;
    first_new = 1;
  }
  for (std::size_t k = first_new; k < scores.size(); ++k) {
    if (!has_best_ || scores[k] > best_sum_ / best_count_) {
      has_best_ = true;
      best_ = pending_[k];
      best_sum_ = scores[k];
      best_count_ = 1;
    }
  }
  pending_.clear();
  pending_has_best_ = false;
  ++iteration_;
}

Policy RandomSearch::recommend() const { return best_; }

nlohmann::json RandomSearch::settings() const {
  return {{"policies_per_iteration", settings_.policies_per_iteration},
          {"reevaluate_best", settings_.reevaluate_best}};
}

nlohmann::json RandomSearch::state_fields() const {
  nlohmann::json s;
  s["rng"] = rng_.save();
  s["pending"] = policies_to_json(pending_);
  s["pending_has_best"] = pending_has_best_;
  s["has_best"] = has_best_;
  s["best"] = vector_to_json(best_);
  s["best_sum"] = best_sum_;
  s["best_count"] = best_count_;
  s["iteration"] = iteration_;
  return s;
}

void RandomSearch::restore_fields(const nlohmann::json& s) {
  // Read and checked, then assigned; a throw midway is undone by StatefulLearner::restore.
  const auto n = static_cast<Eigen::Index>(space_.size());
  Rng rng = rng_from_state(s);
  auto pending = policies_from_json(state_at(s, "pending"), n, "pending");
  Policy best = vector_from_json(state_at(s, "best"), n, "best");
  rng_ = rng;
  pending_ = std::move(pending);
  pending_has_best_ = state_field<bool>(s, "pending_has_best");
  has_best_ = state_field<bool>(s, "has_best");
  best_ = best;
  best_sum_ = state_field<double>(s, "best_sum");
  best_count_ = state_field<int>(s, "best_count");
  iteration_ = state_field<int>(s, "iteration");
}

std::unique_ptr<Learner> make_random_search(const ConfigNode& node, const ParameterSpace& space,
                                            Seed seed) {
  node.check_keys({"name", "policies_per_iteration", "reevaluate_best"});
  RandomSearchSettings s;
  s.policies_per_iteration =
      setting_count(node, "policies_per_iteration", s.policies_per_iteration, 1);
  s.reevaluate_best = node.get_bool("reevaluate_best", s.reevaluate_best);
  if (s.reevaluate_best && s.policies_per_iteration < 2) {
    node.at("policies_per_iteration").fail("at least 2 when reevaluate_best is true");
  }
  return std::make_unique<RandomSearch>(space, s, seed);
}

}  // namespace laylearn
