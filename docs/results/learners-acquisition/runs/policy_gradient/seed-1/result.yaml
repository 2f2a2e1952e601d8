policy:
  slowdown_dist: 214.6074030935159
  slowdown_factor: 0.9214875989214608
  capture_angle: 26.980514250948897
  capture_dist: 138.7825124879944
  turn_cutoff: 139.67371046301363
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.26
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 11570.504000003722
seed: 1
