#include "learn/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "learn/learner_settings.hpp"
#include "learn/learner_state.hpp"

namespace laylearn {

namespace {
constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// base moved along dimension j by `step` increments, towards the side with room for it.
Policy offset_vertex(const ParameterSpace& space, const Policy& base, std::size_t j, double step) {
  const auto& d = space[j];
  const double delta = step * d.increment;
  const auto i = static_cast<Eigen::Index>(j);
  Policy p = base;
  if (base[i] + delta <= d.upper) {
    p[i] = base[i] + delta;
  } else if (base[i] - delta >= d.lower) {
    p[i] = base[i] - delta;
  } else {  // the range is narrower than the step: take the farther bound
    p[i] = (d.upper - base[i] >= base[i] - d.lower) ? d.upper : d.lower;
  }
  return p;
}

const char* phase_name(int phase) {
  static const char* names[] = {"start",        "reflect",     "expand",
                                "contract_out", "contract_in", "rebuild"};
  return names[phase];
}
}  // namespace

NelderMead::NelderMead(const ParameterSpace& space, NelderMeadSettings settings, Seed /*seed*/)
    : space_(space), settings_(settings) {
  // The method draws no random numbers; the seed is accepted for the common factory signature.
  const Policy x0 = space.initial();
  vertices_.push_back(x0);
  for (std::size_t j = 0; j < space.size(); ++j) {
    vertices_.push_back(offset_vertex(space, x0, j, settings_.initial_step));
  }
  sums_.assign(vertices_.size(), 0.0);
  counts_.assign(vertices_.size(), 0);
  centroid_ = reflected_ = x0;
}

std::vector<std::size_t> NelderMead::ranking() const {
  std::vector<std::size_t> r;
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    if (counts_[v] > 0) r.push_back(v);
  }
  std::stable_sort(r.begin(), r.end(),
                   [&](std::size_t a, std::size_t b) { return value(a) > value(b); });
  return r;
}

Policy NelderMead::along(double k, const Policy& from) const {
  return space_.clamp(centroid_ + k * (from - centroid_));
}

std::vector<Candidate> NelderMead::ask() {
  pending_.clear();
  pending_vertices_.clear();
  std::string role = phase_name(static_cast<int>(phase_));
  switch (phase_) {
    case Phase::start:
      for (std::size_t v = 0; v < vertices_.size(); ++v) {
        pending_.push_back(vertices_[v]);
        pending_vertices_.push_back(v);
      }
      break;
    case Phase::reflect: {
      const auto r = ranking();
      worst_ = r.back();
      centroid_ = Policy::Zero(vertices_[0].size());
      for (std::size_t v = 0; v < vertices_.size(); ++v) {
        if (v != worst_) centroid_ += vertices_[v];
      }
      centroid_ /= static_cast<double>(vertices_.size() - 1);
      reflected_ = along(-settings_.reflection, vertices_[worst_]);
      pending_.push_back(reflected_);
      pending_vertices_.push_back(kNone);
      for (std::size_t k = 0;
           k < static_cast<std::size_t>(settings_.reevaluate) && k + 1 < r.size(); ++k) {
        pending_.push_back(vertices_[r[k]]);
        pending_vertices_.push_back(r[k]);
      }
      break;
    }
    case Phase::expand:
      pending_.push_back(along(settings_.expansion, reflected_));
      pending_vertices_.push_back(kNone);
      break;
    case Phase::contract_out:
      pending_.push_back(along(settings_.contraction, reflected_));
      pending_vertices_.push_back(kNone);
      break;
    case Phase::contract_in:
      pending_.push_back(along(settings_.contraction, vertices_[worst_]));
      pending_vertices_.push_back(kNone);
      break;
    case Phase::rebuild:
      for (std::size_t v : rebuild_) {
        pending_.push_back(vertices_[v]);
        pending_vertices_.push_back(v);
      }
      break;
  }
  std::vector<Candidate> out;
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    out.push_back(make_candidate(pending_[k], pending_vertices_[k] == kNone ? role : "vertex"));
  }
  return out;
}

void NelderMead::replace_worst(const Policy& p, double score) {
  vertices_[worst_] = p;
  sums_[worst_] = score;
  counts_[worst_] = 1;
  phase_ = Phase::reflect;
  maybe_restart();
}

void NelderMead::begin_shrink() {
  const std::size_t b = ranking().front();
  rebuild_.clear();
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    if (v == b) continue;
    vertices_[v] = space_.clamp(vertices_[b] + settings_.shrink * (vertices_[v] - vertices_[b]));
    sums_[v] = 0;
    counts_[v] = 0;
    rebuild_.push_back(v);
  }
  phase_ = Phase::rebuild;
}

void NelderMead::maybe_restart() {
  if (settings_.restart_below <= 0) return;
  const std::size_t b = ranking().front();
  const Eigen::VectorXd inc = space_.increments();
  double spread = 0;
  for (const auto& x : vertices_) {
    spread = std::max(spread, ((x - vertices_[b]).cwiseAbs().cwiseQuotient(inc)).maxCoeff());
  }
  if (spread < settings_.restart_below) rebuild_around(b);
}

void NelderMead::rebuild_around(std::size_t b) {
  rebuild_.clear();
  std::size_t j = 0;
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    if (v == b) continue;
    vertices_[v] = offset_vertex(space_, vertices_[b], j++, settings_.initial_step);
    sums_[v] = 0;
    counts_[v] = 0;
    rebuild_.push_back(v);
  }
  phase_ = Phase::rebuild;
}

void NelderMead::tell(std::span<const Evaluated> batch) {
  const auto scores = told_scores(batch, pending_.size(), name());
  for (std::size_t k = 0; k < scores.size(); ++k) {
    if (pending_vertices_[k] == kNone) continue;
    sums_[pending_vertices_[k]] += scores[k];
    counts_[pending_vertices_[k]] += 1;
  }
  const Policy trial = pending_.front();
  const double s = scores.front();
  pending_.clear();
  pending_vertices_.clear();
  switch (phase_) {
    case Phase::start:
    case Phase::rebuild:
      phase_ = Phase::reflect;
      maybe_restart();
      break;
    case Phase::reflect: {
      reflected_score_ = s;
      double best = -HUGE_VAL, second_worst = HUGE_VAL;
      for (std::size_t v = 0; v < vertices_.size(); ++v) {
        best = std::max(best, value(v));
        if (v != worst_) second_worst = std::min(second_worst, value(v));
      }
      if (s > best) {
        phase_ = Phase::expand;
      } else if (s > second_worst) {
        replace_worst(reflected_, s);
      } else if (s > value(worst_)) {
        phase_ = Phase::contract_out;
      } else {
        phase_ = Phase::contract_in;
      }
      break;
    }
    case Phase::expand:
      if (s > reflected_score_) {
        replace_worst(trial, s);
      } else {
        replace_worst(reflected_, reflected_score_);
      }
      break;
    case Phase::contract_out:
      if (s >= reflected_score_) {
        replace_worst(trial, s);
      } else {
        begin_shrink();
      }
      break;
    case Phase::contract_in:
      if (s > value(worst_)) {
        replace_worst(trial, s);
      } else {
        begin_shrink();
      }
      break;
  }
}

Policy NelderMead::recommend() const {
  const auto r = ranking();
  return r.empty() ? space_.initial() : vertices_[r.front()];
}

nlohmann::json NelderMead::settings() const {
  return {{"initial_step", settings_.initial_step},
          {"reevaluate", settings_.reevaluate},
          {"restart_below", settings_.restart_below},
          {"reflection", settings_.reflection},
          {"expansion", settings_.expansion},
          {"contraction", settings_.contraction},
          {"shrink", settings_.shrink}};
}

nlohmann::json NelderMead::state_fields() const {
  nlohmann::json s;
  s["vertices"] = policies_to_json(vertices_);
  s["sums"] = sums_;
  s["counts"] = counts_;
  s["phase"] = static_cast<int>(phase_);
  s["worst"] = worst_;
  s["centroid"] = vector_to_json(centroid_);
  s["reflected"] = vector_to_json(reflected_);
  s["reflected_score"] = reflected_score_;
  s["pending"] = policies_to_json(pending_);
  nlohmann::json pv = nlohmann::json::array();
  for (auto v : pending_vertices_) pv.push_back(v == kNone ? -1 : static_cast<long>(v));
  s["pending_vertices"] = pv;
  s["rebuild"] = rebuild_;
  return s;
}

void NelderMead::restore_fields(const nlohmann::json& s) {
  // Read and checked, then assigned; a throw midway is undone by StatefulLearner::restore.
  const auto n = static_cast<Eigen::Index>(space_.size());
  const std::size_t nv = space_.size() + 1;
  auto vertices = policies_from_json(state_at(s, "vertices"), n, "vertices");
  auto sums = state_field<std::vector<double>>(s, "sums");
  auto counts = state_field<std::vector<int>>(s, "counts");
  const int phase = state_field<int>(s, "phase");
  const auto worst = state_field<std::size_t>(s, "worst");
  auto pending = policies_from_json(state_at(s, "pending"), n, "pending");
  auto pv = state_field<std::vector<long>>(s, "pending_vertices");
  auto rebuild = state_field<std::vector<std::size_t>>(s, "rebuild");
  bool ok = vertices.size() == nv && sums.size() == nv && counts.size() == nv && phase >= 0 &&
            phase <= 5 && worst < nv && pv.size() == pending.size();
  for (long v : pv) ok = ok && v >= -1 && v < static_cast<long>(nv);
  for (auto v : rebuild) ok = ok && v < nv;
  if (!ok) throw std::invalid_argument("learner state: nelder_mead state is inconsistent");
  vertices_ = std::move(vertices);
  sums_ = std::move(sums);
  counts_ = std::move(counts);
  phase_ = static_cast<Phase>(phase);
  worst_ = worst;
  centroid_ = vector_from_json(state_at(s, "centroid"), n, "centroid");
  reflected_ = vector_from_json(state_at(s, "reflected"), n, "reflected");
  reflected_score_ = state_field<double>(s, "reflected_score");
  pending_ = std::move(pending);
  pending_vertices_.clear();
  for (long v : pv) pending_vertices_.push_back(v < 0 ? kNone : static_cast<std::size_t>(v));
  rebuild_ = std::move(rebuild);
}

std::unique_ptr<Learner> make_nelder_mead(const ConfigNode& node, const ParameterSpace& space,
                                          Seed seed) {
  node.check_keys({"name", "initial_step", "reevaluate", "restart_below", "reflection", "expansion",
                   "contraction", "shrink"});
  NelderMeadSettings s;
  s.initial_step = setting_number(node, "initial_step", s.initial_step, 0, 1000, true);
  s.reevaluate = setting_count(node, "reevaluate", s.reevaluate, 0);
  s.restart_below = setting_number(node, "restart_below", s.restart_below, 0, 1000);
  s.reflection = setting_number(node, "reflection", s.reflection, 0, 10, true);
  s.expansion = setting_number(node, "expansion", s.expansion, 1, 10, true);
  s.contraction = setting_number(node, "contraction", s.contraction, 0, 1);
  s.shrink = setting_number(node, "shrink", s.shrink, 0, 1);
  if (s.contraction <= 0 || s.contraction >= 1) node.at("contraction").fail("a number in (0, 1)");
  if (s.shrink <= 0 || s.shrink >= 1) node.at("shrink").fail("a number in (0, 1)");
  return std::make_unique<NelderMead>(space, s, seed);
}

}  // namespace laylearn
