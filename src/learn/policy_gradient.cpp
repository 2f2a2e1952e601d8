#include "learn/policy_gradient.hpp"

#include <cmath>
#include <stdexcept>

namespace laylearn {

std::string to_string(StepConvention c) {
  return c == StepConvention::unit ? "unit" : "per_increment";
}

StepConvention step_convention_from_string(const std::string& s) {
  if (s == "per_increment") return StepConvention::per_increment;
  if (s == "unit") return StepConvention::unit;
  throw std::invalid_argument("unknown step convention '" + s + "'");
}

PolicyGradient::PolicyGradient(ParameterSpace space, PolicyGradientSettings settings, Seed seed)
    : space_(std::move(space)), settings_(settings), rng_(seed), base_(space_.initial()) {
  // With fewer policies one of S-_i, S+_i is always empty and no step can ever be taken.
  const int minimum = settings_.include_base ? 3 : 2;
  if (settings_.policies_per_iteration < minimum) {
    throw std::invalid_argument("policies_per_iteration must be at least " +
                                std::to_string(minimum));
  }
  if (!(std::isfinite(settings_.step_size) && settings_.step_size > 0)) {
    throw std::invalid_argument("step_size must be a finite number > 0");
  }
}

// Step 1: make t policies: the base itself (unless include_base is false) and random
// perturbations of it. Each perturbation sets dimension i to one of {theta_i - eps_i, theta_i,
// theta_i + eps_i}, uniformly at random, independently per dimension.
std::vector<Candidate> PolicyGradient::ask() {
  const auto n = static_cast<Eigen::Index>(space_.size());
  pending_.clear();
  for (int k = 0; k < settings_.policies_per_iteration; ++k) {
    Signs s = Signs::Zero(n);
    const bool is_base = settings_.include_base && k == 0;
    if (!is_base) {
      for (Eigen::Index i = 0; i < n; ++i) s[i] = rng_.sign();
    }
    pending_.push_back(s);
  }
  std::vector<Candidate> batch;
  for (const Signs& s : pending_) batch.push_back(candidate(s));
  return batch;
}

// The evaluated values are clamped to the bounds; the policy still counts in the set of the sign
// that was drawn (docs/policy-gradient.md).
Candidate PolicyGradient::candidate(const Signs& s) const {
  Candidate c;
  c.values = space_.clamp(base_ + space_.increments().cwiseProduct(s.cast<double>()));
  nlohmann::json signs = nlohmann::json::object();
  for (std::size_t i = 0; i < space_.size(); ++i) {
    signs[space_[i].name] = s[static_cast<Eigen::Index>(i)];
  }
  c.annotations["signs"] = signs;
  return c;
}

// Step 2, evaluating all t policies, happened outside: `batch` holds their scores.
void PolicyGradient::tell(std::span<const Evaluated> batch) {
  if (pending_.empty()) throw std::logic_error("PolicyGradient::tell without ask");
  if (batch.size() != pending_.size()) {
    throw std::invalid_argument("PolicyGradient::tell: " + std::to_string(batch.size()) +
                                " scores for " + std::to_string(pending_.size()) + " policies");
  }
  std::vector<double> scores;
  for (const Evaluated& e : batch) {
    if (!std::isfinite(e.score))
      throw std::invalid_argument("PolicyGradient::tell: a non-finite score");
    scores.push_back(e.score);
  }
  const Eigen::VectorXd a = policy_gradient_adjustment(pending_, scores);  // steps 3 and 4
  base_ = policy_gradient_step(space_, base_, a, settings_);               // step 5
  pending_.clear();
}

Eigen::VectorXd policy_gradient_adjustment(std::span<const Signs> signs,
                                           std::span<const double> scores) {
  if (signs.empty() || signs.size() != scores.size()) {
    throw std::invalid_argument("policy_gradient_adjustment: one score per policy needed");
  }
  const Eigen::Index n = signs[0].size();
  Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    // Step 3: split the policies into S-_i, S0_i, S+_i by the value they gave dimension i and
    // average the scores in each set.
    double sum[3] = {0, 0, 0};
    int count[3] = {0, 0, 0};
    for (std::size_t p = 0; p < signs.size(); ++p) {
      const int set = signs[p][i] + 1;  // 0: S-, 1: S0, 2: S+
      sum[set] += scores[p];
      ++count[set];
    }
    // An empty S-_i or S+_i gives no evidence which way to move: A_i = 0.
    if (count[0] == 0 || count[2] == 0) continue;
    const double avg_minus = sum[0] / count[0];
    const double avg_plus = sum[2] / count[2];
    // Step 4: A_i = 0 if avg(S0_i) is greater than both avg(S+_i) and avg(S-_i); otherwise
    // A_i = avg(S+_i) - avg(S-_i). An empty S0_i cannot be greater than anything.
    const bool stay = count[1] > 0 && sum[1] / count[1] > avg_plus && sum[1] / count[1] > avg_minus;
    a[i] = stay ? 0.0 : avg_plus - avg_minus;
  }
  return a;
}

Policy policy_gradient_step(const ParameterSpace& space, const Policy& base,
                            const Eigen::VectorXd& adjustment,
                            const PolicyGradientSettings& settings) {
  // Step 5: normalise A to unit length, multiply by eta and add it to the base policy, "so that
  // the policy is adjusted by a fixed amount each time". An all-zero A leaves the base unchanged.
  const double length = adjustment.norm();
  if (length == 0) return base;
  Eigen::VectorXd move = settings.step_size * adjustment / length;
  if (settings.step_convention == StepConvention::per_increment) {
    move = move.cwiseProduct(space.increments());
  }
  return space.clamp(base + move);
}

nlohmann::json PolicyGradient::settings() const {
  return {{"policies_per_iteration", settings_.policies_per_iteration},
          {"step_size", settings_.step_size},
          {"include_base", settings_.include_base},
          {"step_convention", to_string(settings_.step_convention)}};
}

nlohmann::json PolicyGradient::state_fields() const {
  nlohmann::json pending = nlohmann::json::array();
  for (const Signs& s : pending_) pending.push_back(std::vector<int>(s.begin(), s.end()));
  return {{"base", space_.to_json(base_)}, {"rng", rng_.save()}, {"pending", pending}};
}

void PolicyGradient::restore_fields(const nlohmann::json& state) {
  if (!state.is_object()) throw std::invalid_argument("policy gradient state: not an object");
  Policy base = space_.from_json(state_at(state, "base"), "learner state");
  Rng rng = rng_from_state(state);
  std::vector<Signs> pending;
  for (const auto& list : state_at(state, "pending")) {
    const auto v = list.get<std::vector<int>>();
    if (v.size() != space_.size()) throw std::invalid_argument("pending signs of the wrong size");
    Signs s(static_cast<Eigen::Index>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] < -1 || v[i] > 1) throw std::invalid_argument("a pending sign not in {-1, 0, 1}");
      s[static_cast<Eigen::Index>(i)] = v[i];
    }
    pending.push_back(s);
  }
  if (!pending.empty() &&
      pending.size() != static_cast<std::size_t>(settings_.policies_per_iteration)) {
    throw std::invalid_argument("pending batch of the wrong size");
  }
  base_ = base;
  rng_ = rng;
  pending_ = std::move(pending);
}

}  // namespace laylearn
