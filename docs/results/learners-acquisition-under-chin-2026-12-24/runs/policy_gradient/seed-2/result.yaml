policy:
  slowdown_dist: 189.65499117879202
  slowdown_factor: 0.8653670565633322
  capture_angle: 8.005420738227617
  capture_dist: 101.22732250064358
  turn_cutoff: 76.1815247987542
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.14
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 26357.672000001457
seed: 2
