policy:
  slowdown_dist: 317.3785830885465
  slowdown_factor: 0.39314501637526966
  capture_angle: 55.82142183194481
  capture_dist: 91.28453425613809
  turn_cutoff: 34.240921403845434
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.97
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 13948.752000002982
seed: 2
