# The paper's stack (configs/paper.yaml) with overlapping layers (docs/layered-learning.md,
# "Overlapping layers"): the acquisition layer learns the gait's front and rear body heights
# together with its five parameters, from the values the gait layer learned, with the gait
# space's increments and bounds. Everything else is configs/paper.yaml. The gait layer learns
# for speed alone; the body heights that place the camera and the chest the ball meets are then
# re-opened in the layer whose trials they decide (docs/results/reopen.md).
#   laylearn run configs/paper-overlapping.yaml --out runs/paper-overlapping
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
