# The experiment of Fidelman & Stone (2004) as a stack of two layers (docs/layered-learning.md):
# layer 1 learns the gait from the hand-tuned initial gait (as configs/gait.yaml), layer 2 learns
# ball acquisition walking on the gait layer 1 learned (as configs/acquisition.yaml, with the gait
# handed over by `uses:` instead of a file). facts.md sections 4 and 5.
#   laylearn run configs/paper.yaml --out runs/paper
# `laylearn reproduce` (docs/reproduce.md) learns this stack three times (gaits A, B and C).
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
    uses: [gait]                 # the learned gait becomes the task's `gait:` setting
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
