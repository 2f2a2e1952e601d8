layer: gait_C
seed: 3
robots: 2
backend: {name: threads}
task:
  name: gait_traversal
  timed_distance_mm: 1600
  turnaround_mm: 1100
  time_limit_s: 25
space:
  - {name: front_locus_height, unit: cm, initial: 2, increment: 0.35, lower: 0.5, upper: 4}
  - {name: front_locus_x, unit: cm, initial: 0.5, increment: 0.35, lower: -2, upper: 3}
  - {name: front_locus_y, unit: cm, initial: 2, increment: 0.35, lower: -3, upper: 5}
  - {name: rear_locus_height, unit: cm, initial: 2, increment: 0.35, lower: 0.5, upper: 4}
  - {name: rear_locus_x, unit: cm, initial: 0, increment: 0.35, lower: -2, upper: 3}
  - {name: rear_locus_y, unit: cm, initial: -2, increment: 0.35, lower: -5, upper: 3}
  - {name: locus_length, unit: cm, initial: 6, increment: 0.35, lower: 0, upper: 10}
  - {name: skew_multiplier, unit: "", initial: 0.5, increment: 0.05, lower: 0, upper: 1.5}
  - {name: front_body_height, unit: cm, initial: 11, increment: 0.35, lower: 8, upper: 13}
  - {name: rear_body_height, unit: cm, initial: 12, increment: 0.35, lower: 8, upper: 13}
  - {name: locus_time, unit: s, initial: 0.5, increment: 0.016, lower: 0.25, upper: 1.5}
  - {name: ground_fraction, unit: "", initial: 0.5, increment: 0.05, lower: 0.2, upper: 0.8}
learner:
  name: policy_gradient
  policies_per_iteration: 15
  step_size: 2
  include_base: false
  step_convention: per_increment
trials_per_policy: 3
budget:
  iterations: 23
final_trials: 30
