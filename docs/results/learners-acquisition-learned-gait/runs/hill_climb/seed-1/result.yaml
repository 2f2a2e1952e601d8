policy:
  slowdown_dist: 200
  slowdown_factor: 0.75
  capture_angle: 5
  capture_dist: 110
  turn_cutoff: 90
task: "ball_acquisition"
layer: "acquisition"
learner: "hill_climb"
score: 0.22
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 24379.23199999883
seed: 1
