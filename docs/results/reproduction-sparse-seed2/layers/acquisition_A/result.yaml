policy:
  slowdown_dist: 202.5899828849032
  slowdown_factor: 0.6675029213188184
  capture_angle: 6.350569958084701
  capture_dist: 96.63172386926534
  turn_cutoff: 95.00211621603295
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.78
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 20481.528000000468
seed: 2
