// A two-layer benchmark stack for the stack tests: the top layer's optimum is the bottom
// layer's learned policy moved by (1, 0) (shifted_quadratic, docs/benchmark-tasks.md).
#pragma once

#include <string>

namespace laylearn::testing {

inline std::string two_layer_experiment(int trial_wall_ms = 0, int iterations = 8) {
  const std::string ms = std::to_string(trial_wall_ms), it = std::to_string(iterations);
  return R"(seed: 5
robots: 2
layers:
  - name: base
    task: {name: noisy_quadratic, optimum: {a: 3, b: -2}, noise_sd: 0.5, trial_wall_ms: )" +
         ms + R"(}
    space:
      - {name: a, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: b, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, include_base: true}
    trials_per_policy: 2
    budget: {iterations: )" +
         it + R"(}
    final_trials: 20
  - name: top
    uses: [base]
    task: {name: shifted_quadratic, offset: {x: 1}, shift: {x: a, y: b}, noise_sd: 0.5, trial_wall_ms: )" +
         ms + R"(}
    space:
      - {name: x, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, include_base: true}
    trials_per_policy: 2
    budget: {iterations: )" +
         it + R"(}
    final_trials: 20
)";
}

// The same stack with the top layer re-opening the base layer's a (with the base layer's
// increment and bounds) and b (with its own), or with the given `reopen:` block.
inline std::string reopening_experiment(
    int trial_wall_ms = 0,
    const std::string& reopen = "    reopen:\n"
                                "      - layer: base\n"
                                "        parameters: [a, {name: b, increment: 0.25, lower: "
                                "-5, upper: 5}]\n") {
  std::string e = two_layer_experiment(trial_wall_ms);
  const std::string anchor = "    uses: [base]\n";
  e.insert(e.find(anchor) + anchor.size(), reopen);
  return e;
}

// The two-layer stack, then a layer refining base's a and b in top's task with top's policy held
// (`refine:`), and a layer above it handed the refined base result.
inline std::string refine_layer() {
  return R"(  - name: base_refined
    refine: {layer: base, in: top, parameters: [a, {name: b, increment: 0.25}]}
    learner: {name: policy_gradient, policies_per_iteration: 8, include_base: true}
    trials_per_policy: 2
    budget: {iterations: 8}
    final_trials: 20
)";
}
inline std::string refining_experiment(int trial_wall_ms = 0) {
  const std::string ms = std::to_string(trial_wall_ms);
  return two_layer_experiment(trial_wall_ms) + refine_layer() + R"(  - name: top_again
    uses: [{layer: base_refined, as: lower}]
    task: {name: shifted_quadratic, offset: {x: 1}, shift: {x: a, y: b}, noise_sd: 0.5, trial_wall_ms: )" +
         ms + R"(}
    space:
      - {name: x, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, include_base: true}
    trials_per_policy: 2
    budget: {iterations: 4}
    final_trials: 20
)";
}

// The two-layer stack with the top layer learning base's a and b concurrently (`concurrent:`),
// one base trial per two of its own, weight 0.5, from base's initial policy.
inline std::string concurrent_experiment(int trial_wall_ms = 0) {
  std::string e = two_layer_experiment(trial_wall_ms);
  const std::string anchor = "    uses: [base]\n";
  e.insert(e.find(anchor) + anchor.size(),
           "    concurrent: {layer: base, every: 2, weight: 0.5, from: initial}\n");
  return e;
}

// The two-layer stack with its top layer learned apart, on a lower policy fixed at (0, 0), and a
// layer joining the two at the seam: base's b and top's x learned (x with its own increment), the
// rest held (`seam:`).
inline std::string seam_experiment(int trial_wall_ms = 0) {
  std::string e = two_layer_experiment(trial_wall_ms);
  e.replace(e.find("    uses: [base]\n"), 17, "");
  e.replace(e.find("task: {name: shifted_quadratic,"), 31,
            "task: {name: shifted_quadratic, lower: {a: 0, b: 0},");
  return e + R"(  - name: joined
    seam: {layer: base, in: top, parameters: [b], own: [{name: x, increment: 0.25}]}
    learner: {name: policy_gradient, policies_per_iteration: 8, include_base: true}
    trials_per_policy: 2
    budget: {iterations: 6}
    final_trials: 20
)";
}

}  // namespace laylearn::testing
