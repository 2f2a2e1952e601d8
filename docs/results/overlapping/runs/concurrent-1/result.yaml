policy:
  slowdown_dist: 204.15859097779446
  slowdown_factor: 0.6267870065963949
  capture_angle: 26.725307668088355
  capture_dist: 120.25186725246824
  turn_cutoff: 62.46005941732231
  gait.front_body_height: 10.883023175764222
  gait.rear_body_height: 10.454925366753121
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 1.614961681928082
score_unit: "success rate + 0.002 x mm/s (gait)"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 15359.400000000434
seed: 1
