policy:
  slowdown_dist: 189.88597392803044
  slowdown_factor: 0.8518144124963001
  capture_angle: 5.995246350629347
  capture_dist: 164.77739556426312
  turn_cutoff: 74.17769755511587
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.07
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 14076.136000001929
seed: 3
