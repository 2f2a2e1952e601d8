policy:
  slowdown_dist: 181.41001674732019
  slowdown_factor: 0.7664261615770716
  capture_angle: 39.971877732476045
  capture_dist: 121.20094544211263
  turn_cutoff: 69.10387714684086
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.41
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 18199.736000004283
seed: 3
