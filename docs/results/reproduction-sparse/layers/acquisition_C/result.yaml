policy:
  slowdown_dist: 177.9635579099321
  slowdown_factor: 0.47609472627860006
  capture_angle: 21.577742941637354
  capture_dist: 87.7832246635513
  turn_cutoff: 22.850520207493748
task: "ball_acquisition"
layer: "acquisition_C"
learner: "policy_gradient"
score: 0.84
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 19922.680000004162
seed: 1
