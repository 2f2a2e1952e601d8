// The ask/tell interface every learner implements. Budget, logs, checkpoints and trial
// accounting live once around it (runs/learning_run.hpp), not inside each learner.
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/parameter_space.hpp"

namespace laylearn {

// A policy the learner wants evaluated, with whatever the learner wants logged beside it
// (the policy gradient logs the perturbation signs it drew: {"signs": {name: -1|0|1}}).
struct Candidate {
  Policy values;
  nlohmann::json annotations = nlohmann::json::object();
};

// A candidate and its score (higher is better), as told back to the learner.
struct Evaluated {
  Candidate candidate;
  double score = 0;
};

class Learner {
 public:
  virtual ~Learner() = default;
  virtual std::string name() const = 0;
  // One iteration's batch. Every returned policy lies within the space's bounds.
  virtual std::vector<Candidate> ask() = 0;
  // The scores of the batch last asked for, in the order asked.
  virtual void tell(std::span<const Evaluated> batch) = 0;
  // The policy the learner would hand over now (the policy gradient's base policy).
  virtual Policy recommend() const = 0;
  // The learner's settings, logged with every iteration (e.g. step_size, step_convention).
  virtual nlohmann::json settings() const = 0;
  // Everything needed to continue exactly, random generator included; restore() takes what
  // state() gave and throws std::invalid_argument if it does not fit this learner and space.
  virtual nlohmann::json state() const = 0;
  virtual void restore(const nlohmann::json& state) = 0;
};

}  // namespace laylearn
