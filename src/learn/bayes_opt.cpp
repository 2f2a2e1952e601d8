#include "learn/bayes_opt.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "learn/learner_settings.hpp"
#include "learn/learner_state.hpp"

namespace laylearn {

namespace {
double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi); }
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }
}  // namespace

BayesOpt::BayesOpt(const ParameterSpace& space, BayesOptSettings settings, Seed seed)
    : space_(space), settings_(settings), rng_(seed), recommended_(space.initial()) {
  const int n = static_cast<int>(space.size());
  if (settings_.initial_points == 0) {
    settings_.initial_points = std::max(settings_.policies_per_iteration, n + 1);
  }
  lo_ = space.lower();
  width_ = space.upper() - lo_;
  // The initial design: the initial policy and a Latin hypercube (one point in each of m slices
  // of every dimension, slices matched across dimensions by random permutations).
  design_.push_back(space.initial());
  const int m = settings_.initial_points - 1;
  if (m > 0) {
    Eigen::MatrixXd u(m, n);
    for (int i = 0; i < n; ++i) {
      std::vector<int> perm(static_cast<std::size_t>(m));
      std::iota(perm.begin(), perm.end(), 0);
      for (int k = m - 1; k > 0; --k) {
        std::swap(perm[static_cast<std::size_t>(k)],
                  perm[rng_.below(static_cast<std::uint64_t>(k) + 1)]);
      }
      for (int k = 0; k < m; ++k)
        u(k, i) = (perm[static_cast<std::size_t>(k)] + rng_.uniform01()) / m;
    }
    for (int k = 0; k < m; ++k) design_.push_back(from_unit(u.row(k).transpose()));
  }
}

Eigen::VectorXd BayesOpt::to_unit(const Policy& p) const {
  Eigen::VectorXd u(p.size());
  for (Eigen::Index i = 0; i < p.size(); ++i)
    u[i] = width_[i] > 0 ? (p[i] - lo_[i]) / width_[i] : 0;
  return u;
}

Policy BayesOpt::from_unit(const Eigen::VectorXd& u) const {
  return space_.clamp(lo_ + u.cwiseMax(0.0).cwiseMin(1.0).cwiseProduct(width_));
}

std::vector<std::size_t> BayesOpt::gp_points() const {
  const auto cap = static_cast<std::size_t>(settings_.max_points);
  std::vector<std::size_t> all(ys_.size());
  std::iota(all.begin(), all.end(), 0);
  if (all.size() <= cap) return all;
  std::vector<std::size_t> by_score = all;
  std::stable_sort(by_score.begin(), by_score.end(),
                   [&](std::size_t a, std::size_t b) { return ys_[a] > ys_[b]; });
  std::vector<bool> use(all.size(), false);
  for (std::size_t k = 0; k < cap / 2; ++k) use[by_score[k]] = true;
  std::size_t taken = cap / 2;
  for (std::size_t k = all.size(); k-- > 0 && taken < cap;) {
    if (!use[k]) {
      use[k] = true;
      ++taken;
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (use[k]) out.push_back(k);
  }
  return out;
}

GaussianProcess BayesOpt::fit(const std::vector<std::size_t>& use,
                              const std::vector<Eigen::VectorXd>& extra_x,
                              const std::vector<double>& extra_y) const {
  const auto rows = static_cast<Eigen::Index>(use.size() + extra_x.size());
  Eigen::MatrixXd x(rows, static_cast<Eigen::Index>(space_.size()));
  Eigen::VectorXd y(rows);
  Eigen::Index r = 0;
  for (std::size_t i : use) {
    x.row(r) = to_unit(xs_[i]).transpose();
    y[r++] = ys_[i];
  }
  for (std::size_t k = 0; k < extra_x.size(); ++k) {
    x.row(r) = extra_x[k].transpose();
    y[r++] = extra_y[k];
  }
  return GaussianProcess(x, y, hyper_);
}

Eigen::VectorXd BayesOpt::maximise_acquisition(const GaussianProcess& gp, double incumbent) {
  const Eigen::Index n = static_cast<Eigen::Index>(space_.size());
  auto tidy = [&](Eigen::VectorXd u) {
    for (Eigen::Index i = 0; i < n; ++i) u[i] = width_[i] > 0 ? std::clamp(u[i], 0.0, 1.0) : 0.0;
    return u;
  };
  auto acquisition = [&](const Eigen::VectorXd& u) {
    double mean = 0, var = 0;
    gp.predict(u, mean, var);
    const double sd = std::sqrt(var);
    if (settings_.acquisition == "ucb") return mean + settings_.ucb_beta * sd;
    const double gain = mean - incumbent;
    if (sd < 1e-12) return std::max(gain, 0.0);
    const double z = gain / sd;
    return gain * normal_cdf(z) + sd * normal_pdf(z);
  };
  // Random candidates over the cube, and a quarter as many near the current recommendation.
  std::vector<std::pair<double, Eigen::VectorXd>> pool;
  const Eigen::VectorXd centre = to_unit(recommended_);
  for (int k = 0; k < settings_.candidates + settings_.candidates / 4; ++k) {
    Eigen::VectorXd u(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      u[i] = k < settings_.candidates ? rng_.uniform01() : centre[i] + 0.05 * rng_.normal();
    }
    u = tidy(u);
    pool.emplace_back(acquisition(u), u);
  }
  std::stable_sort(pool.begin(), pool.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  // Refine the three best by compass search (step 0.05 of the range, halved to 0.005).
  std::pair<double, Eigen::VectorXd> best = pool.front();
  for (std::size_t c = 0; c < std::min<std::size_t>(3, pool.size()); ++c) {
    auto [value, u] = pool[c];
    for (double step = 0.05; step >= 0.005;) {
      bool moved = false;
      for (Eigen::Index i = 0; i < n; ++i) {
        for (double dir : {-1.0, 1.0}) {
          Eigen::VectorXd v = u;
          v[i] += dir * step;
          v = tidy(v);
          const double a = acquisition(v);
          if (a > value) {
            value = a;
            u = v;
            moved = true;
          }
        }
      }
      if (!moved) step /= 2;
    }
    if (value > best.first) best = {value, u};
  }
  return best.second;
}

std::vector<Candidate> BayesOpt::ask() {
  std::vector<Candidate> out;
  // Asking again before telling gives the same batch: the design points it took are not lost
  // and no acquisition work is redone.
  if (!pending_.empty()) {
    for (std::size_t k = 0; k < pending_.size(); ++k) {
      out.push_back(
          make_candidate(pending_[k], k < pending_design_ ? "design" : settings_.acquisition));
    }
    return out;
  }
  const auto t = static_cast<std::size_t>(settings_.policies_per_iteration);
  while (!design_.empty() && pending_.size() < t) {
    pending_.push_back(design_.front());
    design_.erase(design_.begin());
    out.push_back(make_candidate(pending_.back(), "design"));
  }
  pending_design_ = pending_.size();
  if (pending_.size() == t) return out;
  // Constant liar: each chosen point joins the GP with a made-up score, so the next choice
  // of the batch looks elsewhere; hyperparameters stay those fitted to the real scores.
  const auto use = gp_points();
  double incumbent = -HUGE_VAL;
  {
    const GaussianProcess gp = fit(use, {}, {});
    for (std::size_t i : use) incumbent = std::max(incumbent, gp.mean(to_unit(xs_[i])));
  }
  double lie = 0;
  const auto [mn, mx] = std::minmax_element(ys_.begin(), ys_.end());
  if (settings_.liar == "min") lie = *mn;
  if (settings_.liar == "max") lie = *mx;
  if (settings_.liar == "mean") lie = std::accumulate(ys_.begin(), ys_.end(), 0.0) / ys_.size();
  std::vector<Eigen::VectorXd> lie_x;
  std::vector<double> lie_y;
  for (const auto& p : pending_) {
    lie_x.push_back(to_unit(p));
    lie_y.push_back(lie);
  }
  while (pending_.size() < t) {
    const GaussianProcess gp = fit(use, lie_x, lie_y);
    const Eigen::VectorXd u = maximise_acquisition(gp, incumbent);
    pending_.push_back(from_unit(u));
    lie_x.push_back(to_unit(pending_.back()));
    lie_y.push_back(lie);
    out.push_back(make_candidate(pending_.back(), settings_.acquisition));
  }
  return out;
}

void BayesOpt::tell(std::span<const Evaluated> batch) {
  const auto scores = told_scores(batch, pending_.size(), name());
  for (std::size_t k = 0; k < scores.size(); ++k) {
    xs_.push_back(pending_[k]);
    ys_.push_back(scores[k]);
  }
  pending_.clear();
  const auto use = gp_points();
  Eigen::MatrixXd x(static_cast<Eigen::Index>(use.size()),
                    static_cast<Eigen::Index>(space_.size()));
  Eigen::VectorXd y(static_cast<Eigen::Index>(use.size()));
  for (std::size_t r = 0; r < use.size(); ++r) {
    x.row(static_cast<Eigen::Index>(r)) = to_unit(xs_[use[r]]).transpose();
    y[static_cast<Eigen::Index>(r)] = ys_[use[r]];
  }
  std::optional<double> noise_var;
  if (settings_.noise_sd >= 0) {
    const double sd = settings_.noise_sd / GaussianProcess::target_sd(y);
    noise_var = sd * sd;
  }
  hyper_ = GaussianProcess::fit_hyper(x, y, noise_var);
  has_hyper_ = true;
  const GaussianProcess gp(x, y, hyper_);
  double best = -HUGE_VAL;
  for (std::size_t r = 0; r < use.size(); ++r) {
    const double m = gp.mean(x.row(static_cast<Eigen::Index>(r)).transpose());
    if (m > best) {
      best = m;
      recommended_ = xs_[use[r]];
    }
  }
}

nlohmann::json BayesOpt::settings() const {
  return {{"policies_per_iteration", settings_.policies_per_iteration},
          {"initial_points", settings_.initial_points},
          {"acquisition", settings_.acquisition},
          {"ucb_beta", settings_.ucb_beta},
          {"liar", settings_.liar},
          {"noise_sd", settings_.noise_sd},
          {"max_points", settings_.max_points},
          {"candidates", settings_.candidates}};
}

nlohmann::json BayesOpt::state_fields() const {
  nlohmann::json s;
  s["rng"] = rng_.save();
  s["design"] = policies_to_json(design_);
  s["xs"] = policies_to_json(xs_);
  s["ys"] = ys_;
  s["pending"] = policies_to_json(pending_);
  s["pending_design"] = pending_design_;
  s["hyper"] = {hyper_.lengthscale, hyper_.signal_var, hyper_.noise_var};
  s["has_hyper"] = has_hyper_;
  s["recommended"] = vector_to_json(recommended_);
  return s;
}

void BayesOpt::restore_fields(const nlohmann::json& s) {
  // Read and checked, then assigned; a throw midway is undone by StatefulLearner::restore.
  const auto n = static_cast<Eigen::Index>(space_.size());
  Rng rng = rng_from_state(s);
  auto design = policies_from_json(state_at(s, "design"), n, "design");
  auto xs = policies_from_json(state_at(s, "xs"), n, "xs");
  auto ys = state_field<std::vector<double>>(s, "ys");
  auto pending = policies_from_json(state_at(s, "pending"), n, "pending");
  const Eigen::VectorXd h = vector_from_json(state_at(s, "hyper"), 3, "hyper");
  Policy recommended = vector_from_json(state_at(s, "recommended"), n, "recommended");
  const bool has_hyper = state_field<bool>(s, "has_hyper");
  if (xs.size() != ys.size() || (has_hyper && xs.empty()) || !(h[0] > 0) || !(h[1] > 0) ||
      h[2] < 0) {
    throw std::invalid_argument("learner state: bayes_opt state is inconsistent");
  }
  rng_ = rng;
  design_ = std::move(design);
  xs_ = std::move(xs);
  ys_ = std::move(ys);
  pending_design_ = state_field<std::size_t>(s, "pending_design");
  if (pending_design_ > pending.size()) {
    throw std::invalid_argument("learner state: bayes_opt pending_design exceeds the batch");
  }
  pending_ = std::move(pending);
  hyper_ = {h[0], h[1], h[2]};
  has_hyper_ = has_hyper;
  recommended_ = recommended;
}

std::unique_ptr<Learner> make_bayes_opt(const ConfigNode& node, const ParameterSpace& space,
                                        Seed seed) {
  node.check_keys({"name", "policies_per_iteration", "initial_points", "acquisition", "ucb_beta",
                   "liar", "noise_sd", "max_points", "candidates"});
  BayesOptSettings s;
  s.policies_per_iteration =
      setting_count(node, "policies_per_iteration", s.policies_per_iteration, 1);
  s.initial_points = setting_count(node, "initial_points", 0, 0);
  if (s.initial_points != 0 && s.initial_points < s.policies_per_iteration) {
    node.at("initial_points")
        .fail("0 (automatic) or at least policies_per_iteration (" +
              std::to_string(s.policies_per_iteration) + ")");
  }
  s.acquisition = setting_choice(node, "acquisition", s.acquisition, {"ei", "ucb"});
  s.ucb_beta = setting_number(node, "ucb_beta", s.ucb_beta, 0, 100);
  s.liar = setting_choice(node, "liar", s.liar, {"min", "mean", "max"});
  if (node.has("noise_sd")) s.noise_sd = setting_number(node, "noise_sd", 0, 0, 1e12);
  s.max_points = setting_count(node, "max_points", s.max_points, 10);
  s.candidates = setting_count(node, "candidates", s.candidates, 10);
  return std::make_unique<BayesOpt>(space, s, seed);
}

}  // namespace laylearn
