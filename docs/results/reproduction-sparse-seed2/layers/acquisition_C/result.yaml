policy:
  slowdown_dist: 191.66727168542968
  slowdown_factor: 0.7911013162508445
  capture_angle: 12.515827023616907
  capture_dist: 107.06629568557817
  turn_cutoff: 41.01054926156738
task: "ball_acquisition"
layer: "acquisition_C"
learner: "policy_gradient"
score: 0.2
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 17477.208000004386
seed: 2
