policy:
  slowdown_dist: 240.57217452724728
  slowdown_factor: 0.6651554616562098
  capture_angle: 27.80304238217315
  capture_dist: 121.66749844580848
  turn_cutoff: 76.90557151615712
  gait.front_body_height: 10.989188317592468
  gait.rear_body_height: 10.273348507277598
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 1.598010200048403
score_unit: "success rate + 0.002 x mm/s (gait)"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 16526.503999999404
seed: 2
