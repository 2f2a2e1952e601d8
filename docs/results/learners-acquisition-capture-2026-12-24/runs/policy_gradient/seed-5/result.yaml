policy:
  slowdown_dist: 209.65457704162526
  slowdown_factor: 0.6869536920357758
  capture_angle: 11.217561973352476
  capture_dist: 107.9364212568417
  turn_cutoff: 69.7750443127031
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.9
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 13905.032000002091
seed: 5
