policy:
  slowdown_dist: 204.95715430863217
  slowdown_factor: 0.980926075099724
  capture_angle: 21.031787028396018
  capture_dist: 141.72005660925402
  turn_cutoff: 114.29603617752797
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.03
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 28884.943999982726
seed: 1
