policy:
  slowdown_dist: 429.18079069856697
  slowdown_factor: 1
  capture_angle: 10.483134682211396
  capture_dist: 417.3416546411834
  turn_cutoff: 32.70412479202845
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.21
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 14092.728000003079
seed: 5
