// --trials-out FILE, which `evaluate` and `acquisition evaluate` share: one JSON line per trial
// ({"evaluation", "trial", the outcome, "robot_seconds", then the trial's own detail}), written
// atomically once every evaluation is in, in job order whatever the order they finished in.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "eval/evaluator.hpp"

namespace laylearn::cli {

// Refuses a --trials-out whose folder does not exist, before any trial is run.
void check_trials_out(const std::optional<std::string>& path);

// How a trial's outcome is written: its value ("value": a number) or, for binary rewards,
// whether it succeeded ("success": trial_succeeded in core/task.hpp).
enum class TrialValue { number, success };

std::string trial_lines(const std::vector<EvalResult>& results, TrialValue value);

}  // namespace laylearn::cli
