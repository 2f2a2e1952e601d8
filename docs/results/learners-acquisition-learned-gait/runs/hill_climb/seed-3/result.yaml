policy:
  slowdown_dist: 210
  slowdown_factor: 0.9500000000000002
  capture_angle: 15
  capture_dist: 130
  turn_cutoff: 70
task: "ball_acquisition"
layer: "acquisition"
learner: "hill_climb"
score: 0.29
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 22890.200000002053
seed: 3
