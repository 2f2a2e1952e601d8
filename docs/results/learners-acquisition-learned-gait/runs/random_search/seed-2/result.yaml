policy:
  slowdown_dist: 696.3042888564312
  slowdown_factor: 0.34667548747494414
  capture_angle: 43.9465075250116
  capture_dist: 133.82055092203726
  turn_cutoff: 117.85775387607075
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.41
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 20086.99200000637
seed: 2
