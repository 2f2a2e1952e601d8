policy:
  slowdown_dist: 208.64315667999998
  slowdown_factor: 0.8422917834
  capture_angle: 17.749625740000006
  capture_dist: 119.91342467999999
  turn_cutoff: 83.13917380000001
task: "ball_acquisition"
layer: "acquisition"
learner: "nelder_mead"
score: 0.28
score_unit: "success rate"
final_trials: 100
iterations: 29
trials: 856
robot_seconds: 21822.943999996853
seed: 2
