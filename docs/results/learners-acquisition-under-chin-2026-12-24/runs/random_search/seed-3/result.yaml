policy:
  slowdown_dist: 868.5275728298726
  slowdown_factor: 0.13346280660235832
  capture_angle: 3.9076341790497904
  capture_dist: 39.32773370605391
  turn_cutoff: 170.71815355462957
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.19
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 19604.39199993709
seed: 3
