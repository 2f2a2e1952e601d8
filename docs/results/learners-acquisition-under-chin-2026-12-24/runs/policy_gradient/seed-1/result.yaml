policy:
  slowdown_dist: 174.79930294785123
  slowdown_factor: 0.5668862171699408
  capture_angle: 4.522716722021199
  capture_dist: 83.94971760113698
  turn_cutoff: 58.56775147484364
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.3
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 16047.272000004696
seed: 1
