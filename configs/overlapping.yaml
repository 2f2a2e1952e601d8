# The overlapping forms against sequential layered learning on the paper's layers, as one stack
# (docs/results/overlapping.md measured the same arms on the reproduction's gait A, five seeds):
# the paper's gait layer (configs/paper.yaml's), then on the gait it learns
#   - acquisition: the paper's sequential acquisition layer (the gait frozen);
#   - acquisition_reopened: the same layer and budget, learning the gait's front and rear body
#     heights with its five parameters (`reopen:`, partial concurrent learning);
#   - gait_refined: after the sequential layer, the two heights re-optimised in its task with its
#     learned policy held (`refine:`, previous learned layer refinement; 5 iterations, a choice);
#   - acquisition_concurrent: the heights learned with the five parameters from the gait layer's
#     learned values, each candidate also timed on one traversal per 4 trials and scored
#     success rate + 0.002 x mm/s (`concurrent:`; the weight, 0.6 of success rate for 300 mm/s,
#     is a choice: nothing in either task fixes it).
# The acquisition layers learn side by side on one pool of robots once the gait is frozen.
#   laylearn run configs/overlapping.yaml --out runs/overlapping
seed: 1
robots: 2
layers:
  - name: gait
    task:
      name: gait_traversal
      timed_distance_mm: 1600    # timed between y = -800 and +800 mm, after a 300 mm run-up
      turnaround_mm: 1100
      time_limit_s: 25
    space_file: gait-space.yaml  # the 12 parameters, the hand-tuned initial gait, the increments
    learner:
      name: policy_gradient
      policies_per_iteration: 15 # Kohl & Stone: t = 15 perturbations, no base
      step_size: 2
      include_base: false
      step_convention: per_increment
    trials_per_policy: 3         # each policy timed over 3 traversals
    budget: {iterations: 23}     # 1035 traversals
    final_trials: 30
  - name: acquisition
    uses: [gait]                 # sequential: the learned gait, frozen
    task:
      name: ball_acquisition
      mode: continuous           # trials follow on from where the last ended, as on the robot
      time_limit_s: 60
      near_wall_mm: 200
      perception: perception.yaml
    space_file: acquisition-space.yaml  # Table II increments, Table III initial policy
    learner:
      name: policy_gradient
      policies_per_iteration: 8  # t (Table II)
      step_size: 2               # eta (Table II)
      include_base: true         # the base policy and t - 1 perturbations
      step_convention: per_increment
    trials_per_policy: 12        # n (Fig. 4)
    budget: {iterations: 10}
    final_trials: 100
  - name: acquisition_reopened
    uses: [gait]                 # the learned gait becomes the task's `gait:` setting
    reopen:                      # ... with these two of its parameters learned here
      - {layer: gait, parameters: [front_body_height, rear_body_height]}
    task:
      name: ball_acquisition
      mode: continuous           # trials follow on from where the last ended, as on the robot
      time_limit_s: 60
      near_wall_mm: 200
      perception: perception.yaml
    space_file: acquisition-space.yaml  # Table II increments, Table III initial policy
    learner:
      name: policy_gradient
      policies_per_iteration: 8  # t (Table II)
      step_size: 2               # eta (Table II)
      include_base: true         # the base policy and t - 1 perturbations
      step_convention: per_increment
    trials_per_policy: 12        # n (Fig. 4)
    budget: {iterations: 10}
    final_trials: 100
  - name: gait_refined
    refine: {layer: gait, in: acquisition, parameters: [front_body_height, rear_body_height]}
    learner:
      name: policy_gradient
      policies_per_iteration: 8
      step_size: 2
      include_base: true
      step_convention: per_increment
    trials_per_policy: 12
    budget: {iterations: 5}
    final_trials: 100
  - name: acquisition_concurrent
    uses: [gait]                 # the learned gait becomes the task's `gait:` setting
    concurrent: {layer: gait, parameters: [front_body_height, rear_body_height], every: 4,
                 weight: 0.002}
    task:
      name: ball_acquisition
      mode: continuous           # trials follow on from where the last ended, as on the robot
      time_limit_s: 60
      near_wall_mm: 200
      perception: perception.yaml
    space_file: acquisition-space.yaml  # Table II increments, Table III initial policy
    learner:
      name: policy_gradient
      policies_per_iteration: 8  # t (Table II)
      step_size: 2               # eta (Table II)
      include_base: true         # the base policy and t - 1 perturbations
      step_convention: per_increment
    trials_per_policy: 12        # n (Fig. 4)
    budget: {iterations: 10}
    final_trials: 100
