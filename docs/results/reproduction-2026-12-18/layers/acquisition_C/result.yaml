policy:
  slowdown_dist: 211.29354627331955
  slowdown_factor: 0.7040195800779089
  capture_angle: 15.987031612225959
  capture_dist: 158.18036675261314
  turn_cutoff: 101.14531448519497
task: "ball_acquisition"
layer: "acquisition_C"
learner: "policy_gradient"
score: 0.16
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 12252.696000001995
seed: 1
