policy:
  slowdown_dist: 178.19997477605753
  slowdown_factor: 0.4422613954559586
  capture_angle: 39.07995523902119
  capture_dist: 113.83293112637966
  turn_cutoff: 69.29640706813967
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.92
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 8762.727999999861
seed: 1
