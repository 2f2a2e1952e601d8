layer: acquisition_A
seed: 5
robots: 2
backend: {name: threads}
task:
  name: ball_acquisition
  mode: continuous
  time_limit_s: 60
  near_wall_mm: 200
  perception: configs/perception.yaml
  gait: docs/results/reproduction/layers/gait_A/result.yaml
  reopen: {gait: [front_body_height, rear_body_height]}
  hold: OUT/seq-5/result.yaml
space:
  - {name: gait.front_body_height, unit: cm, initial: 12.292408822466635, increment: 0.35, lower: 8, upper: 13}
  - {name: gait.rear_body_height, unit: cm, initial: 10.68101765395585, increment: 0.35, lower: 8, upper: 13}
learner:
  name: policy_gradient
  policies_per_iteration: 8
  step_size: 2
  include_base: true
  step_convention: per_increment
trials_per_policy: 12
budget:
  iterations: 5
final_trials: 100
