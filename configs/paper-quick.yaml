# A demonstration budget of configs/paper.yaml (the same two layers, tiny budgets), used by
# configs/reproduce-quick.yaml (`laylearn reproduce --quick`): the gait layer 2 iterations of
# t = 4 perturbations x 1 traversal, the acquisition layer 2 iterations of t = 4 policies x 6
# trials. Shows every step of the pipeline in minutes; its numbers are not the paper's.
#   laylearn run configs/paper-quick.yaml --out runs/paper-quick
seed: 1
robots: 2
layers:
  - name: gait
    task: {name: gait_traversal, timed_distance_mm: 1600, turnaround_mm: 1100, time_limit_s: 25}
    space_file: gait-space.yaml
    learner:
      name: policy_gradient
      policies_per_iteration: 4
      step_size: 2
      include_base: false
      step_convention: per_increment
    trials_per_policy: 1
    budget: {iterations: 2}
    final_trials: 2
  - name: acquisition
    uses: [gait]
    task: {name: ball_acquisition, mode: continuous, time_limit_s: 60, near_wall_mm: 200,
           perception: perception.yaml}
    space_file: acquisition-space.yaml
    learner:
      name: policy_gradient
      policies_per_iteration: 4
      step_size: 2
      include_base: true
      step_convention: per_increment
    trials_per_policy: 6
    budget: {iterations: 2}
    final_trials: 12
