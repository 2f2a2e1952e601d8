# A demonstration budget of configs/gait.yaml (scripts/main-job.sh): the same layer 1, the
# policy gradient with 8 random perturbations per iteration, eta = 2, 3 traversals per policy,
# for 4 iterations (96 traversals, about 25 minutes of robot time), 2 robots.
#   laylearn learn configs/gait-demo.yaml --out runs/gait-demo
layer: gait
seed: 1
robots: 2
task:
  name: gait_traversal
  timed_distance_mm: 1600
  turnaround_mm: 1100
  time_limit_s: 25
space_file: gait-space.yaml
learner:
  name: policy_gradient
  policies_per_iteration: 8
  step_size: 2
  include_base: false
  step_convention: per_increment
trials_per_policy: 3
budget: {iterations: 4}
final_trials: 6
