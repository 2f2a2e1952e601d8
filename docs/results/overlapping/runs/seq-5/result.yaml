policy:
  slowdown_dist: 201.35449165335518
  slowdown_factor: 0.8860236636126092
  capture_angle: 16.23139800469165
  capture_dist: 83.28847202226393
  turn_cutoff: 51.474653025371374
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.01
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 34035.279999968676
seed: 5
