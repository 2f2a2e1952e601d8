policy:
  slowdown_dist: 705.4532403047032
  slowdown_factor: 0
  capture_angle: 39.13416523823819
  capture_dist: 116.7892477463938
  turn_cutoff: 72.09450448215996
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.91
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 19868.15200001061
seed: 3
