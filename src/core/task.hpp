// What the evaluator runs: a task makes robots ("workers"); a worker runs a policy's trials.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/parameter_space.hpp"
#include "core/seed.hpp"

namespace laylearn {

class ConfigNode;  // core/config_node.hpp

// The outcome of one trial. `value` is the task's per-trial measurement (a traversal's speed in
// mm/s, 1 or 0 for a capture); `robot_seconds` is simulated (or physical) robot time the trial
// took; `detail` holds anything else worth logging (falls, near-wall start, ...).
struct TrialOutcome {
  double value = 0;
  double robot_seconds = 0;
  nlohmann::json detail = nlohmann::json::object();

  nlohmann::json to_json() const;
  static TrialOutcome from_json(const nlohmann::json& j);  // throws nlohmann::json::exception
  bool operator==(const TrialOutcome&) const = default;
};

// Whether a trial of a task whose trials succeed or fail (value 1 or 0: ball_acquisition, the
// binary benchmark tasks) succeeded. The one place that reads a value as a success: summaries,
// progress lines and trial logs all ask here.
inline bool trial_succeeded(const TrialOutcome& t) { return t.value > 0.5; }

// Called as each trial finishes (trial index within the evaluation, its outcome).
using TrialCallback = std::function<void(int trial, const TrialOutcome&)>;

// One robot. A worker is owned by one thread at a time. evaluate() runs `trials` trials of one
// policy in order on this robot and must be a pure function of (policy, trials, seed): it sets
// its world up from `seed` first, whatever it ran before. Trial k draws from seed.child(k).
class Worker {
 public:
  virtual ~Worker() = default;
  virtual std::vector<TrialOutcome> evaluate(const Policy& policy, int trials, const Seed& seed,
                                             const TrialCallback& on_trial) = 0;
};

// The values one trial can take, inclusive.
struct ValueRange {
  double lo = 0, hi = 0;
};

// What one trial is, and how a policy's trials become its score (higher is better).
class Task {
 public:
  virtual ~Task() = default;
  virtual std::string name() const = 0;
  virtual const ParameterSpace& space() const = 0;
  virtual std::string score_unit() const = 0;  // "mm/s", "success rate", ...
  virtual std::unique_ptr<Worker> make_worker() const = 0;
  // The default is the mean of the trial values (mean speed, capture rate).
  virtual double aggregate(std::span<const TrialOutcome> trials) const;
  // The range of one trial's value where the task declares one (a success is 1, a failure 0):
  // a robot's reply outside it is refused as a fault (eval/trial_check.hpp). None by default.
  virtual std::optional<ValueRange> trial_value_range() const { return std::nullopt; }
  // What a set of this task's trials came to, as `laylearn evaluate` prints it (docs/evaluator.md,
  // "Measuring any task"). The default: {"trials", "score" (aggregate()), "score_unit",
  // "mean_value" and its "ci95" ({"lo", "hi", "method"}: Wilson's when every value is 0 or 1,
  // Student's t otherwise; null for fewer than two values), "robot_seconds"}. A task adds what it
  // knows about its trials under its own name (ball_acquisition: captures near a wall, falls...).
  virtual nlohmann::ordered_json summarise(std::span<const TrialOutcome> trials) const;
};

// Builds a task from a config's task node (its name and settings), the layer's space and the
// folder of the config file (relative paths in the node start there); bad settings are
// InputErrors. The task registry (tasks/task_registry.hpp) holds one per task name.
using TaskFactory = std::function<std::unique_ptr<Task>(
    const ConfigNode& task_node, const ParameterSpace& space, const std::filesystem::path& dir)>;

}  // namespace laylearn
