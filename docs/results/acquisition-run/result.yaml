policy:
  slowdown_dist: 218.3822497293352
  slowdown_factor: 0.7834432794274685
  capture_angle: 8.518496692631286
  capture_dist: 74.09029866938026
  turn_cutoff: 80.08865247988474
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.27
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 37767.24799996669
seed: 1
