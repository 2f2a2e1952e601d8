policy:
  slowdown_dist: 161.9653042832195
  slowdown_factor: 0.7977408598064878
  capture_angle: 7.021632132185529
  capture_dist: 124.73301289805674
  turn_cutoff: 66.67410900153747
task: "ball_acquisition"
layer: "acquisition_B"
learner: "policy_gradient"
score: 0.11
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 11396.208000000108
seed: 1
