policy:
  slowdown_dist: 243.87919018599644
  slowdown_factor: 0.8125865233322085
  capture_angle: 27.026963065798483
  capture_dist: 106.91130167793887
  turn_cutoff: 67.09736865312762
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.02
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 17209.567999983607
seed: 3
