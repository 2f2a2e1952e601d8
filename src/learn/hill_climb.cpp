#include "learn/hill_climb.hpp"

#include "learn/learner_settings.hpp"
#include "learn/learner_state.hpp"

namespace laylearn {

HillClimb::HillClimb(const ParameterSpace& space, HillClimbSettings settings, Seed seed)
    : space_(space), settings_(settings), rng_(seed), current_(space.initial()) {}

std::vector<Candidate> HillClimb::ask() {
  pending_.assign(1, current_);
  std::vector<Candidate> out{make_candidate(current_, "current")};
  const Eigen::VectorXd eps = settings_.step * space_.increments();
  while (static_cast<int>(pending_.size()) < settings_.policies_per_iteration) {
    Eigen::VectorXd signs(eps.size());
    // An all-zero draw is the current policy again, already in the batch: draw again.
    do {
      for (Eigen::Index i = 0; i < signs.size(); ++i) signs[i] = rng_.sign();
    } while (signs.cwiseAbs().sum() == 0);
    const Policy p = space_.clamp(current_ + signs.cwiseProduct(eps));
    pending_.push_back(p);
    Candidate c = make_candidate(p, "neighbour");
    nlohmann::json sj = nlohmann::json::object();
    for (std::size_t i = 0; i < space_.size(); ++i) {
      sj[space_[i].name] = static_cast<int>(signs[static_cast<Eigen::Index>(i)]);
    }
    c.annotations["signs"] = sj;
    out.push_back(std::move(c));
  }
  return out;
}

void HillClimb::tell(std::span<const Evaluated> batch) {
  const auto scores = told_scores(batch, pending_.size(), name());
  // The current policy's score is this iteration's fresh one, never an old (possibly lucky)
  // score, so a noisy high score cannot lock the climber in place.
  std::size_t best = 0;
  for (std::size_t k = 1; k < scores.size(); ++k) {
    if (scores[k] > scores[best]) best = k;
  }
  current_ = pending_[best];
  pending_.clear();
}

nlohmann::json HillClimb::settings() const {
  return {{"policies_per_iteration", settings_.policies_per_iteration}, {"step", settings_.step}};
}

nlohmann::json HillClimb::state_fields() const {
  nlohmann::json s;
  s["rng"] = rng_.save();
  s["current"] = vector_to_json(current_);
  s["pending"] = policies_to_json(pending_);
  return s;
}

void HillClimb::restore_fields(const nlohmann::json& s) {
  // Read and checked, then assigned; a throw midway is undone by StatefulLearner::restore.
  const auto n = static_cast<Eigen::Index>(space_.size());
  Rng rng = rng_from_state(s);
  Policy current = vector_from_json(state_at(s, "current"), n, "current");
  auto pending = policies_from_json(state_at(s, "pending"), n, "pending");
  rng_ = rng;
  current_ = current;
  pending_ = std::move(pending);
}

std::unique_ptr<Learner> make_hill_climb(const ConfigNode& node, const ParameterSpace& space,
                                         Seed seed) {
  node.check_keys({"name", "policies_per_iteration", "step"});
  HillClimbSettings s;
  s.policies_per_iteration =
      setting_count(node, "policies_per_iteration", s.policies_per_iteration, 2);
  s.step = setting_number(node, "step", s.step, 0, 100, true);
  return std::make_unique<HillClimb>(space, s, seed);
}

}  // namespace laylearn
