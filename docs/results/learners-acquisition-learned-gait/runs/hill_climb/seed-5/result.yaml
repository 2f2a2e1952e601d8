policy:
  slowdown_dist: 200
  slowdown_factor: 0.75
  capture_angle: 5
  capture_dist: 70
  turn_cutoff: 70
task: "ball_acquisition"
layer: "acquisition"
learner: "hill_climb"
score: 0.05
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 29564.69599995885
seed: 5
