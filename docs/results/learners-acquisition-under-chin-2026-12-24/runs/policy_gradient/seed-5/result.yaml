policy:
  slowdown_dist: 230.8624885425992
  slowdown_factor: 0.6613812775023563
  capture_angle: 0
  capture_dist: 128.03979188468915
  turn_cutoff: 84.68357750923384
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 21228.743999914965
seed: 5
