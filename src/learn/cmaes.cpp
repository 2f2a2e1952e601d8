#include "learn/cmaes.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "learn/learner_settings.hpp"
#include "learn/learner_state.hpp"

namespace laylearn {

namespace {
// g reflected into [a, b], periodically (period 2 (b - a)).
double mirror(double g, double a, double b) {
  const double w = b - a;
  if (w <= 0) return a;
  double t = std::fmod(g - a, 2 * w);
  if (t < 0) t += 2 * w;
  return t <= w ? a + t : a + 2 * w - t;
}
}  // namespace

Cmaes::Cmaes(const ParameterSpace& space, CmaesSettings settings, Seed seed)
    : space_(space), settings_(settings), rng_(seed) {
  n_ = static_cast<int>(space.size());
  const double n = n_;
  if (settings_.policies_per_iteration == 0) {
    settings_.policies_per_iteration = 4 + static_cast<int>(std::floor(3 * std::log(n)));
  }
  lambda_ = settings_.policies_per_iteration;
  mu_ = lambda_ / 2;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_[i] = std::log((lambda_ + 1) / 2.0) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mueff_ = 1.0 / weights_.squaredNorm();
  cc_ = (4 + mueff_ / n) / (n + 4 + 2 * mueff_ / n);
  cs_ = (mueff_ + 2) / (n + mueff_ + 5);
  c1_ = 2 / ((n + 1.3) * (n + 1.3) + mueff_);
  cmu_ = std::min(1 - c1_, 2 * (mueff_ - 2 + 1 / mueff_) / ((n + 2) * (n + 2) + mueff_));
  damps_ = 1 + 2 * std::max(0.0, std::sqrt((mueff_ - 1) / (n + 1)) - 1) + cs_;
  chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));

  scale_ = space.increments();
  lo_ = space.lower().cwiseQuotient(scale_);
  hi_ = space.upper().cwiseQuotient(scale_);
  mean_ = space.initial().cwiseQuotient(scale_);
  ps_ = pc_ = Eigen::VectorXd::Zero(n_);
  c_ = b_ = Eigen::MatrixXd::Identity(n_, n_);
  d_ = Eigen::VectorXd::Ones(n_);
  sigma_ = settings_.sigma0;
}

Policy Cmaes::to_policy(const Eigen::VectorXd& g) const {
  Policy u(n_);
  for (int i = 0; i < n_; ++i) u[i] = mirror(g[i], lo_[i], hi_[i]);
  return space_.clamp(u.cwiseProduct(scale_));  // the clamp only absorbs rounding at a bound
}

std::vector<Candidate> Cmaes::ask() {
  pending_.clear();
  std::vector<Candidate> out;
  for (int k = 0; k < lambda_; ++k) {
    Eigen::VectorXd z(n_);
    for (int i = 0; i < n_; ++i) z[i] = rng_.normal();
    pending_.push_back(mean_ + sigma_ * (b_ * d_.cwiseProduct(z)));
    out.push_back(make_candidate(to_policy(pending_.back()), "sample"));
  }
  return out;
}

void Cmaes::tell(std::span<const Evaluated> batch) {
  const auto scores = told_scores(batch, pending_.size(), name());
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });

  const Eigen::VectorXd old_mean = mean_;
  Eigen::MatrixXd y(n_, mu_);  // the selected steps, (x - m_old) / sigma
  for (int i = 0; i < mu_; ++i) y.col(i) = (pending_[order[i]] - old_mean) / sigma_;
  const Eigen::VectorXd y_w = y * weights_;
  mean_ = old_mean + sigma_ * y_w;

  const Eigen::MatrixXd inv_sqrt_c = b_ * d_.cwiseInverse().asDiagonal() * b_.transpose();
  ps_ = (1 - cs_) * ps_ + std::sqrt(cs_ * (2 - cs_) * mueff_) * (inv_sqrt_c * y_w);
  const double ps_norm = ps_.norm();
  const double ps_unbias = std::sqrt(1 - std::pow(1 - cs_, 2.0 * (generation_ + 1)));
  const bool hsig = ps_norm / ps_unbias < (1.4 + 2.0 / (n_ + 1)) * chi_n_;
  pc_ = (1 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2 - cc_) * mueff_) : 0.0) * y_w;

  const double delta_h = hsig ? 0.0 : cc_ * (2 - cc_);  // variance lost when the path is stalled
  c_ = (1 - c1_ - cmu_) * c_ + c1_ * (pc_ * pc_.transpose() + delta_h * c_) +
       cmu_ * (y * weights_.asDiagonal() * y.transpose());
  sigma_ *= std::exp((cs_ / damps_) * (ps_norm / chi_n_ - 1));
  ++generation_;
  decompose();
  // A run left going after convergence would shrink sigma to a denormal and divide by it next
  // generation; steps under 1e-12 increments (or over 1e6) mean nothing for a robot anyway.
  sigma_ = std::clamp(sigma_, 1e-12 / d_.maxCoeff(), 1e6 / d_.maxCoeff());
  pending_.clear();
}

void Cmaes::decompose() {
  c_ = 0.5 * (c_ + c_.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c_);
  const Eigen::VectorXd ev = eig.eigenvalues();
  // Rounding can leave a tiny negative eigenvalue; keep the condition number finite.
  const double floor = std::max(ev.maxCoeff(), 1e-300) * 1e-14;
  d_ = ev.cwiseMax(floor).cwiseSqrt();
  b_ = eig.eigenvectors();
}

nlohmann::json Cmaes::settings() const {
  return {{"policies_per_iteration", settings_.policies_per_iteration},
          {"sigma0", settings_.sigma0}};
}

nlohmann::json Cmaes::state_fields() const {
  nlohmann::json s;
  s["rng"] = rng_.save();
  s["mean"] = vector_to_json(mean_);
  s["sigma"] = sigma_;
  s["ps"] = vector_to_json(ps_);
  s["pc"] = vector_to_json(pc_);
  s["c"] = matrix_to_json(c_);
  s["b"] = matrix_to_json(b_);
  s["d"] = vector_to_json(d_);
  s["generation"] = generation_;
  s["pending"] = policies_to_json(pending_);
  return s;
}

void Cmaes::restore_fields(const nlohmann::json& s) {
  // Read and checked, then assigned; a throw midway is undone by StatefulLearner::restore.
  Rng rng = rng_from_state(s);
  Eigen::VectorXd mean = vector_from_json(state_at(s, "mean"), n_, "mean");
  Eigen::VectorXd ps = vector_from_json(state_at(s, "ps"), n_, "ps");
  Eigen::VectorXd pc = vector_from_json(state_at(s, "pc"), n_, "pc");
  Eigen::MatrixXd c = matrix_from_json(state_at(s, "c"), n_, n_, "c");
  Eigen::MatrixXd b = matrix_from_json(state_at(s, "b"), n_, n_, "b");
  Eigen::VectorXd d = vector_from_json(state_at(s, "d"), n_, "d");
  auto pending = policies_from_json(state_at(s, "pending"), n_, "pending");
  const double sigma = state_field<double>(s, "sigma");
  if (!(sigma > 0) || !(d.minCoeff() > 0) ||
      (!pending.empty() && static_cast<int>(pending.size()) != lambda_)) {
    throw std::invalid_argument("learner state: cmaes state is inconsistent");
  }
  rng_ = rng;
  mean_ = mean;
  ps_ = ps;
  pc_ = pc;
  c_ = c;
  b_ = b;
  d_ = d;
  sigma_ = sigma;
  generation_ = state_field<int>(s, "generation");
  pending_ = std::move(pending);
}

std::unique_ptr<Learner> make_cmaes(const ConfigNode& node, const ParameterSpace& space,
                                    Seed seed) {
  node.check_keys({"name", "policies_per_iteration", "sigma0"});
  CmaesSettings s;
  s.policies_per_iteration = setting_count(node, "policies_per_iteration", 0, 0);
  if (s.policies_per_iteration == 1 || s.policies_per_iteration == 2 ||
      s.policies_per_iteration == 3) {
    node.at("policies_per_iteration").fail("0 (the default 4 + floor(3 ln n)) or at least 4");
  }
  s.sigma0 = setting_number(node, "sigma0", s.sigma0, 0, 1e6, true);
  return std::make_unique<Cmaes>(space, s, seed);
}

}  // namespace laylearn
