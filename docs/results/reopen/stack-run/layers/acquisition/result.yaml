policy:
  slowdown_dist: 156.12674211736504
  slowdown_factor: 0.760636460385453
  capture_angle: 12.323632042002107
  capture_dist: 171.81692039611355
  turn_cutoff: 54.64995033040475
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.13
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 31024.168000002304
seed: 1
