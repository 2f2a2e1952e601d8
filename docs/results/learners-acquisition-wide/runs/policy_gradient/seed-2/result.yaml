policy:
  slowdown_dist: 269.1892577751025
  slowdown_factor: 0.47099215873381006
  capture_angle: 24.810938024977556
  capture_dist: 151.9136574289849
  turn_cutoff: 179.88727469283288
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.1
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 30148.663999940123
seed: 2
