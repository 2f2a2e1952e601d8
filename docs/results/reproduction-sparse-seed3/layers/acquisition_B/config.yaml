layer: acquisition_B
seed: 3
robots: 2
backend: {name: threads}
task:
  name: ball_acquisition
  mode: continuous
  time_limit_s: 60
  near_wall_mm: 200
  perception: perception.yaml
  gait: /work/measure/repro-seed3/layers/gait_B/result.yaml
space:
  - {name: slowdown_dist, unit: mm, initial: 200, increment: 10, lower: 0, upper: 1000}
  - {name: slowdown_factor, unit: "", initial: 0.8, increment: 0.05, lower: 0, upper: 1}
  - {name: capture_angle, unit: deg, initial: 15, increment: 5, lower: 0, upper: 90}
  - {name: capture_dist, unit: mm, initial: 110, increment: 10, lower: 0, upper: 500}
  - {name: turn_cutoff, unit: deg, initial: 90, increment: 10, lower: 0, upper: 180}
learner:
  name: policy_gradient
  policies_per_iteration: 8
  step_size: 2
  include_base: true
  step_convention: per_increment
trials_per_policy: 12
budget:
  iterations: 10
final_trials: 100
