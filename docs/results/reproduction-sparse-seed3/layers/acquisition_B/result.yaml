policy:
  slowdown_dist: 233.7450522180969
  slowdown_factor: 0.7723977531562423
  capture_angle: 22.741772858187325
  capture_dist: 120.27683940707837
  turn_cutoff: 81.69635493456806
task: "ball_acquisition"
layer: "acquisition_B"
learner: "policy_gradient"
score: 0.17
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 29343.191999993443
seed: 3
