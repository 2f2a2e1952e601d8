policy:
  slowdown_dist: 210
  slowdown_factor: 0.7
  capture_angle: 35
  capture_dist: 150
  turn_cutoff: 80
task: "ball_acquisition"
layer: "acquisition"
learner: "hill_climb"
score: 0.42
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 19734.408000005034
seed: 2
