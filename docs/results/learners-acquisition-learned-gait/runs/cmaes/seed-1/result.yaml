policy:
  slowdown_dist: 209.84178839506336
  slowdown_factor: 0.733920346265234
  capture_angle: 1.9382603006243349
  capture_dist: 102.89480266305856
  turn_cutoff: 77.55215598255201
task: "ball_acquisition"
layer: "acquisition"
learner: "cmaes"
score: 0.23
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 22776.423999981143
seed: 1
