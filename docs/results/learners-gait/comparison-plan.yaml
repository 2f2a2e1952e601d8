learners:
  - policy_gradient
  - cmaes
  - bayes_opt
  - hill_climb
  - nelder_mead
  - genetic
  - random_search
seeds: 3
budget_trials: 1035
final_trials: 30
curve_trials: 6
runs:
  policy_gradient:
    layer: gait
    seed: 1
    robots: 1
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
      trials: 1035
    final_trials: 30
  cmaes:
    layer: gait
    seed: 1
    robots: 1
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
    learner: {name: cmaes, policies_per_iteration: 15, sigma0: 1}
    trials_per_policy: 3
    budget:
      trials: 1035
    final_trials: 30
  bayes_opt:
    layer: gait
    seed: 1
    robots: 1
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
    learner: {name: bayes_opt, policies_per_iteration: 15, acquisition: ei, candidates: 1000, initial_points: 15, liar: min, max_points: 200, noise_sd: -1, ucb_beta: 2}
    trials_per_policy: 3
    budget:
      trials: 1035
    final_trials: 30
  hill_climb:
    layer: gait
    seed: 1
    robots: 1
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
    learner: {name: hill_climb, policies_per_iteration: 15, step: 1}
    trials_per_policy: 3
    budget:
      trials: 1035
    final_trials: 30
  nelder_mead:
    layer: gait
    seed: 1
    robots: 1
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
      name: nelder_mead
      contraction: 0.5
      expansion: 2
      initial_step: 2
      reevaluate: 1
      reflection: 1
      restart_below: 0.1
      shrink: 0.5
    trials_per_policy: 3
    budget:
      trials: 1035
    final_trials: 30
  genetic:
    layer: gait
    seed: 1
    robots: 1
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
    learner: {name: genetic, policies_per_iteration: 15, blend_alpha: 0.5, crossover: uniform, crossover_rate: 0.9, elitism: 1, initial_spread: 1, mutation_rate: 0.08333333333333333, mutation_scale: 1, tournament_size: 2}
    trials_per_policy: 3
    budget:
      trials: 1035
    final_trials: 30
  random_search:
    layer: gait
    seed: 1
    robots: 1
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
    learner: {name: random_search, policies_per_iteration: 15, reevaluate_best: false}
    trials_per_policy: 3
    budget:
      trials: 1035
    final_trials: 30
