policy:
  slowdown_dist: 189.51028251372674
  slowdown_factor: 0.7338546752381481
  capture_angle: 6.533871083942021
  capture_dist: 95.23428162671924
  turn_cutoff: 78.38391224126515
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.88
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 18055.216000004188
seed: 3
