policy:
  slowdown_dist: 87.6199268976674
  slowdown_factor: 0.03950231621530009
  capture_angle: 43.18514195498336
  capture_dist: 47.29910723279429
  turn_cutoff: 77.62114643163494
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.17
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 16783.839999959033
seed: 5
