policy:
  slowdown_dist: 245.31798267894135
  slowdown_factor: 0.25255501049185625
  capture_angle: 76.8634772629776
  capture_dist: 71.18048245235038
  turn_cutoff: 10.254804245872808
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.68
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 15241.37600000524
seed: 2
