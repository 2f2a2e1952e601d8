policy:
  slowdown_dist: 216.8430384213304
  slowdown_factor: 0.8
  capture_angle: 17.036190870211648
  capture_dist: 110
  turn_cutoff: 112.35459155739275
task: "ball_acquisition"
layer: "acquisition_C"
learner: "policy_gradient"
score: 0
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 44136.12799993744
seed: 3
