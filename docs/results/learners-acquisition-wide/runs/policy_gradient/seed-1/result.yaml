policy:
  slowdown_dist: 86.8387382358077
  slowdown_factor: 0.5162604106574442
  capture_angle: 34.90901684178312
  capture_dist: 149.72442007785196
  turn_cutoff: 66.14094947091813
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.31
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 29169.35200001238
seed: 1
