# The paper's stack with a third layer: the gait layer of configs/paper.yaml, then two
# acquisition layers on the gait it learned, learning side by side on one pool of robots: the
# paper's sequential one (configs/paper.yaml's) and one that re-opens the gait's two body heights
# (configs/paper-overlapping.yaml's). docs/results/reopen.md.
#   laylearn run docs/results/reopen/stack.yaml --out runs/reopen-stack
seed: 1
robots: 2
layers:
  - name: gait
    task:
      name: gait_traversal
      timed_distance_mm: 1600    # timed between y = -800 and +800 mm, after a 300 mm run-up
      turnaround_mm: 1100
      time_limit_s: 25
    space_file: ../../../configs/gait-space.yaml  # the 12 parameters, the hand-tuned initial gait, the increments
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
    uses: [gait]                 # the learned gait becomes the task's `gait:` setting
    task:
      name: ball_acquisition
      mode: continuous           # trials follow on from where the last ended, as on the robot
      time_limit_s: 60
      near_wall_mm: 200
      perception: ../../../configs/perception.yaml
    space_file: ../../../configs/acquisition-space.yaml  # Table II increments, Table III initial policy
    learner:
      name: policy_gradient
      policies_per_iteration: 8  # t (Table II)
      step_size: 2               # eta (Table II)
      include_base: true         # the base policy and t - 1 perturbations
      step_convention: per_increment
    trials_per_policy: 12        # n (Fig. 4)
    budget: {iterations: 10}
    final_trials: 100
  - name: acquisition_overlapping
    uses: [gait]
    reopen:                      # the gait's body heights learned in this layer
      - {layer: gait, parameters: [front_body_height, rear_body_height]}
    task:
      name: ball_acquisition
      mode: continuous           # trials follow on from where the last ended, as on the robot
      time_limit_s: 60
      near_wall_mm: 200
      perception: ../../../configs/perception.yaml
    space_file: ../../../configs/acquisition-space.yaml  # Table II increments, Table III initial policy
    learner:
      name: policy_gradient
      policies_per_iteration: 8  # t (Table II)
      step_size: 2               # eta (Table II)
      include_base: true         # the base policy and t - 1 perturbations
      step_convention: per_increment
    trials_per_policy: 12        # n (Fig. 4)
    budget: {iterations: 10}
    final_trials: 100
