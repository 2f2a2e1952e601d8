// The small layer the command-line tests learn and measure: a two-parameter noisy quadratic
// (optimum x = 3, y = -2; noise sd 1; 0.25 s of robot time a trial) learned by the policy
// gradient, 6 policies x 2 trials an iteration.
#pragma once

#include <string>

namespace laylearn::testing {

// `budget` is the config's budget map, e.g. "{iterations: 5}" or "{trials: 60}"; no
// final_trials line when `final_trials` is 0 (the config's default, trials_per_policy).
inline std::string small_quadratic(int seed, const std::string& budget, int final_trials = 0) {
  return "layer: q\nseed: " + std::to_string(seed) +
         "\ntask: {name: noisy_quadratic, optimum: {x: 3, y: -2}, noise_sd: 1, "
         "seconds_per_trial: 0.25}\n"
         "space:\n"
         "  - {name: x, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}\n"
         "  - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}\n"
         "learner: {name: policy_gradient, policies_per_iteration: 6, include_base: false}\n"
         "trials_per_policy: 2\n"
         "budget: " +
         budget + "\n" +
         (final_trials > 0 ? "final_trials: " + std::to_string(final_trials) + "\n" : "");
}

}  // namespace laylearn::testing
