policy:
  slowdown_dist: 206.6927196632321
  slowdown_factor: 1
  capture_angle: 17.96591089952586
  capture_dist: 134.49721929113497
  turn_cutoff: 72.18719301406827
task: "ball_acquisition"
layer: "acquisition_C"
learner: "policy_gradient"
score: 0.18
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 12627.032000001038
seed: 1
