policy:
  slowdown_dist: 203.67497623582048
  slowdown_factor: 0.7757058084662677
  capture_angle: 20.167467504860113
  capture_dist: 105.91050532486378
  turn_cutoff: 57.356678990121104
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.87
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 15409.736000004033
seed: 2
