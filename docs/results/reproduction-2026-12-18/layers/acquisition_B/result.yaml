policy:
  slowdown_dist: 206.213697660012
  slowdown_factor: 0.8
  capture_angle: 15
  capture_dist: 91.358907019964
  turn_cutoff: 86.2717814039928
task: "ball_acquisition"
layer: "acquisition_B"
learner: "policy_gradient"
score: 0
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 51881.47999992939
seed: 1
