policy:
  slowdown_dist: 164.96858078296617
  slowdown_factor: 0.8662768978325265
  capture_angle: 37.70179019342276
  capture_dist: 137.7241010699139
  turn_cutoff: 70.11521375211788
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.42
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 20313.68000000718
seed: 2
