// A tiny reproduction (the real robot tasks, one iteration of each layer, one or two trials an
// evaluation) for the tests that run `laylearn reproduce` end to end.
#pragma once

#include <filesystem>
#include <string>

namespace laylearn::testing {

inline std::string configs(const std::string& file) {
  return (std::filesystem::path(LAYLEARN_SOURCE_DIR) / "configs" / file).string();
}

inline std::string tiny_stack() {
  return R"(seed: 3
robots: 2
layers:
  - name: gait
    task: {name: gait_traversal}
    space_file: )" +
         configs("gait-space.yaml") + R"(
    learner: {name: policy_gradient, policies_per_iteration: 2, include_base: false}
    trials_per_policy: 1
    budget: {iterations: 1}
    final_trials: 1
  - name: acquisition
    uses: [gait]
    task: {name: ball_acquisition, time_limit_s: 12, perception: )" +
         configs("perception.yaml") + R"(}
    space_file: )" +
         configs("acquisition-space.yaml") + R"(
    learner: {name: policy_gradient, policies_per_iteration: 3, include_base: true}
    trials_per_policy: 1
    budget: {iterations: 1}
    final_trials: 1
)";
}

inline std::string tiny_plan(const std::string& stack) {
  return "stack: " + stack + R"(
evaluations:
  speed_traversals: 1
  curve_trials: 2
  repeats: 2
  repeat_trials: 2
  table_trials: 1
  cross_trials: 1
  trace_trials: 1
)";
}

}  // namespace laylearn::testing
