policy:
  slowdown_dist: 179.95663715498748
  slowdown_factor: 0.8662768978325265
  capture_angle: 41.984092014000275
  capture_dist: 129.15949742875887
  turn_cutoff: 64.76233647639599
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.32
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 17233.168000006688
seed: 2
