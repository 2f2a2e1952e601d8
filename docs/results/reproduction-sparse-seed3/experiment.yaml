seed: 3
robots: 2
layers:
  - name: gait_A
    uses:
      []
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
  - name: gait_B
    uses:
      []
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
  - name: gait_C
    uses:
      []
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
  - name: acquisition_A
    uses:
      - {layer: gait_A, as: gait}
    task:
      name: ball_acquisition
      mode: continuous
      time_limit_s: 60
      near_wall_mm: 200
      perception: perception.yaml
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
  - name: acquisition_B
    uses:
      - {layer: gait_B, as: gait}
    task:
      name: ball_acquisition
      mode: continuous
      time_limit_s: 60
      near_wall_mm: 200
      perception: perception.yaml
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
  - name: acquisition_C
    uses:
      - {layer: gait_C, as: gait}
    task:
      name: ball_acquisition
      mode: continuous
      time_limit_s: 60
      near_wall_mm: 200
      perception: perception.yaml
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
