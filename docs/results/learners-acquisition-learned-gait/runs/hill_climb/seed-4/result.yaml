policy:
  slowdown_dist: 210
  slowdown_factor: 0.9000000000000001
  capture_angle: 15
  capture_dist: 110
  turn_cutoff: 60
task: "ball_acquisition"
layer: "acquisition"
learner: "hill_climb"
score: 0.06
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 24177.72800000676
seed: 4
