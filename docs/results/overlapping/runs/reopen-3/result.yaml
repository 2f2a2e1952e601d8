policy:
  slowdown_dist: 194.0005826721009
  slowdown_factor: 0.5996639367404586
  capture_angle: 19.020726123171617
  capture_dist: 117.51430311082775
  turn_cutoff: 117.85462527017933
  gait.front_body_height: 10.577254268213984
  gait.rear_body_height: 10.582409918343815
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.89
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 12309.175999999552
seed: 3
