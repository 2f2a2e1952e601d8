// Shared pieces of the learners' saved state: Eigen values as JSON numbers, the header that ties
// a state to one learner, its settings and its parameter space, and the batch-size check of tell().
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <vector>

#include "core/parameter_space.hpp"
#include "core/rng.hpp"
#include "learn/learner.hpp"

namespace laylearn {

// nlohmann::json writes doubles with round-trip precision, so these survive dump() and parse()
// bit for bit. Non-finite values are refused: JSON has no spelling for them.
nlohmann::json vector_to_json(const Eigen::VectorXd& v);
Eigen::VectorXd vector_from_json(const nlohmann::json& j, Eigen::Index size, const char* what);
nlohmann::json matrix_to_json(const Eigen::MatrixXd& m);  // a list of rows
Eigen::MatrixXd matrix_from_json(const nlohmann::json& j, Eigen::Index rows, Eigen::Index cols,
                                 const char* what);
nlohmann::json policies_to_json(const std::vector<Policy>& ps);
std::vector<Policy> policies_from_json(const nlohmann::json& j, Eigen::Index size,
                                       const char* what);

// {"learner": name, "settings": ..., "space": ...}: the part of every state restore() checks.
nlohmann::json state_header(const std::string& learner, const nlohmann::json& settings,
                            const ParameterSpace& space);
// Throws std::invalid_argument unless `state` is an object whose header matches.
void check_state_header(const nlohmann::json& state, const std::string& learner,
                        const nlohmann::json& settings, const ParameterSpace& space);

// The scores of a told batch, after checking it is the batch asked for (its size) and that every
// score is finite. Throws std::invalid_argument otherwise.
std::vector<double> told_scores(std::span<const Evaluated> batch, std::size_t asked,
                                const std::string& learner);

// Reads a JSON field of a state, turning a missing or mistyped field into std::invalid_argument.
template <class T>
T state_field(const nlohmann::json& state, const char* key) {
  try {
    return state.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("learner state: bad field '") + key + "': " + e.what());
  }
}

// A field of a state, or std::invalid_argument naming it.
const nlohmann::json& state_at(const nlohmann::json& state, const char* key);
// The random generator saved under "rng".
Rng rng_from_state(const nlohmann::json& state);

// Candidates without annotations but a "role" ({"role": "reflection"}), for the logs.
Candidate make_candidate(const Policy& p, const std::string& role);

}  // namespace laylearn
