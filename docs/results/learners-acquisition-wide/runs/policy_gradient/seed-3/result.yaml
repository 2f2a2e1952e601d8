policy:
  slowdown_dist: 345.3106907067197
  slowdown_factor: 0.6935291001077788
  capture_angle: 0
  capture_dist: 179.35330565650398
  turn_cutoff: 59.05726430443229
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 24103.815999916824
seed: 3
