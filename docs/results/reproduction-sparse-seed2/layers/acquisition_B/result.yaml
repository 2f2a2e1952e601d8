policy:
  slowdown_dist: 177.17470306947678
  slowdown_factor: 0.8789697131039704
  capture_angle: 30.34297177514627
  capture_dist: 98.96321533669817
  turn_cutoff: 59.08021137046377
task: "ball_acquisition"
layer: "acquisition_B"
learner: "policy_gradient"
score: 0.33
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 14981.328000004072
seed: 2
