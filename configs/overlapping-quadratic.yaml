# Overlapping against sequential layered learning on a benchmark whose answer is known
# (docs/layered-learning.md, "Overlapping layers"). The bottom layer learns the optimum
# (a, b) = (3, -2) of a noisy quadratic. Both upper layers learn the shifted quadratic whose
# optimum is the bottom layer's policy moved by (1, 0), and which also prefers the bottom layer's
# parameters at (0, 0): each trial loses a^2 + b^2. `top` is sequential (the bottom layer frozen)
# and can do no better than about -13. `top_reopened` re-opens a and b, so it can reach 0, at
# (x, y, a, b) = (1, 0, 0, 0). Both learn with the same learner, iterations and trials.
# `bottom_refined` is previous learned layer refinement: a and b re-optimised in top's task with
# top's (x, y) held, which can reach -((x - 1)^2 + y^2) / 2 and no more; `top_on_refined` learns
# the upper task again on the refined bottom. `top_alone` learns the upper task apart, on a lower
# policy fixed at (0, 0), and `joined` joins it with the bottom layer at the seam (combining
# independently learned behaviours): only a and x are learned, b and y held, so it can reach
# -((y - b)^2 + b^2) and no more. `top_concurrent` learns a and b from the bottom layer's initial
# policy together with x and y, each candidate scored in the upper task plus (weight 1) one trial
# of the bottom layer's own task per trial: its best is -6.5, at (a, b) = (1.5, -1) and
# (x, y) = (2.5, -1), the balance of the two tasks. About three seconds on 2 cores.
#   laylearn run configs/overlapping-quadratic.yaml --out runs/overlapping-quadratic
seed: 1
robots: 2
layers:
  - name: bottom
    task: {name: noisy_quadratic, optimum: {a: 3, b: -2}, noise_sd: 1}
    space:
      - {name: a, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: b, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2, include_base: true}
    trials_per_policy: 3
    budget: {iterations: 15}
    final_trials: 30
  - name: top
    uses: [bottom]
    task: {name: shifted_quadratic, offset: {x: 1}, shift: {x: a, y: b}, prefer: {a: 0, b: 0},
           noise_sd: 1}
    space:
      - {name: x, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2, include_base: true}
    trials_per_policy: 3
    budget: {iterations: 30}
    final_trials: 30
  - name: top_reopened
    uses: [bottom]
    reopen:
      - {layer: bottom, parameters: [a, b]}
    task: {name: shifted_quadratic, offset: {x: 1}, shift: {x: a, y: b}, prefer: {a: 0, b: 0},
           noise_sd: 1}
    space:
      - {name: x, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2, include_base: true}
    trials_per_policy: 3
    budget: {iterations: 30}
    final_trials: 30
  - name: bottom_refined
    refine: {layer: bottom, in: top, parameters: [a, b]}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2, include_base: true}
    trials_per_policy: 3
    budget: {iterations: 15}
    final_trials: 30
  - name: top_on_refined
    uses: [{layer: bottom_refined, as: lower}]
    task: {name: shifted_quadratic, offset: {x: 1}, shift: {x: a, y: b}, prefer: {a: 0, b: 0},
           noise_sd: 1}
    space:
      - {name: x, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2, include_base: true}
    trials_per_policy: 3
    budget: {iterations: 30}
    final_trials: 30
  - name: top_alone
    task: {name: shifted_quadratic, lower: {a: 0, b: 0}, offset: {x: 1}, shift: {x: a, y: b},
           prefer: {a: 0, b: 0}, noise_sd: 1}
    space:
      - {name: x, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2, include_base: true}
    trials_per_policy: 3
    budget: {iterations: 30}
    final_trials: 30
  - name: joined
    seam: {layer: bottom, in: top_alone, parameters: [a], own: [x]}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2, include_base: true}
    trials_per_policy: 3
    budget: {iterations: 15}
    final_trials: 30
  - name: top_concurrent
    uses: [bottom]
    concurrent: {layer: bottom, every: 1, weight: 1, from: initial}
    task: {name: shifted_quadratic, offset: {x: 1}, shift: {x: a, y: b}, prefer: {a: 0, b: 0},
           noise_sd: 1}
    space:
      - {name: x, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
      - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 2, include_base: true}
    trials_per_policy: 3
    budget: {iterations: 30}
    final_trials: 30
