policy:
  slowdown_dist: 214.24814563573892
  slowdown_factor: 0.8742059290044878
  capture_angle: 6.215394033790967
  capture_dist: 125.49193338482966
  turn_cutoff: 94.55608879521003
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 35025.49599996141
seed: 1
