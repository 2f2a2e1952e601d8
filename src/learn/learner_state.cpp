#include "learn/learner_state.hpp"

#include <cmath>
#include <stdexcept>

namespace laylearn {

nlohmann::json vector_to_json(const Eigen::VectorXd& v) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) throw std::invalid_argument("learner state: a non-finite number");
    j.push_back(v[i]);
  }
  return j;
}

Eigen::VectorXd vector_from_json(const nlohmann::json& j, Eigen::Index size, const char* what) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != size) {
    throw std::invalid_argument(std::string("learner state: '") + what + "' is not a list of " +
                                std::to_string(size) + " numbers");
  }
  Eigen::VectorXd v(size);
  for (Eigen::Index i = 0; i < size; ++i) {
    const auto& x = j[static_cast<std::size_t>(i)];
    if (!x.is_number()) {
      throw std::invalid_argument(std::string("learner state: '") + what + "' holds a non-number");
    }
    v[i] = x.get<double>();
  }
  return v;
}

nlohmann::json matrix_to_json(const Eigen::MatrixXd& m) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) j.push_back(vector_to_json(m.row(r).transpose()));
  return j;
}

Eigen::MatrixXd matrix_from_json(const nlohmann::json& j, Eigen::Index rows, Eigen::Index cols,
                                 const char* what) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != rows) {
    throw std::invalid_argument(std::string("learner state: '") + what + "' is not a " +
                                std::to_string(rows) + "-row matrix");
  }
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    m.row(r) = vector_from_json(j[static_cast<std::size_t>(r)], cols, what).transpose();
  }
  return m;
}

nlohmann::json policies_to_json(const std::vector<Policy>& ps) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : ps) j.push_back(vector_to_json(p));
  return j;
}

std::vector<Policy> policies_from_json(const nlohmann::json& j, Eigen::Index size,
                                       const char* what) {
  if (!j.is_array()) {
    throw std::invalid_argument(std::string("learner state: '") + what + "' is not a list");
  }
  std::vector<Policy> out;
  for (const auto& p : j) out.push_back(vector_from_json(p, size, what));
  return out;
}

nlohmann::json state_header(const std::string& learner, const nlohmann::json& settings,
                            const ParameterSpace& space) {
  return {{"learner", learner}, {"settings", settings}, {"space", space.to_json()}};
}

void check_state_header(const nlohmann::json& state, const std::string& learner,
                        const nlohmann::json& settings, const ParameterSpace& space) {
  if (!state.is_object()) throw std::invalid_argument("learner state: not a JSON object");
  if (!state.contains("learner") || state["learner"] != learner) {
    throw std::invalid_argument("learner state: made by '" +
                                (state.contains("learner") ? state["learner"].dump() : "?") +
                                "', not by '" + learner + "'");
  }
  if (!state.contains("space") || state["space"] != space.to_json()) {
    throw std::invalid_argument("learner state: made for another parameter space");
  }
  if (!state.contains("settings") || state["settings"] != settings) {
    throw std::invalid_argument("learner state: made with other settings (" +
                                (state.contains("settings") ? state["settings"].dump() : "none") +
                                ", this learner has " + settings.dump() + ")");
  }
}

std::vector<double> told_scores(std::span<const Evaluated> batch, std::size_t asked,
                                const std::string& learner) {
  if (asked == 0) throw std::invalid_argument(learner + ": tell() without a batch asked for");
  if (batch.size() != asked) {
    throw std::invalid_argument(learner + ": told " + std::to_string(batch.size()) +
                                " scores for a batch of " + std::to_string(asked));
  }
  std::vector<double> scores;
  for (const auto& e : batch) {
    if (!std::isfinite(e.score)) throw std::invalid_argument(learner + ": a non-finite score");
    scores.push_back(e.score);
  }
  return scores;
}

const nlohmann::json& state_at(const nlohmann::json& state, const char* key) {
  if (!state.is_object() || !state.contains(key)) {
    throw std::invalid_argument(std::string("learner state: the field '") + key + "' is missing");
  }
  return state[key];
}

Rng rng_from_state(const nlohmann::json& state) {
  Rng rng(0);
  try {
    rng.load(state_field<std::string>(state, "rng"));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("learner state: 'rng': ") + e.what());
  }
  return rng;
}

Candidate make_candidate(const Policy& p, const std::string& role) {
  Candidate c;
  c.values = p;
  c.annotations = {{"role", role}};
  return c;
}

}  // namespace laylearn
