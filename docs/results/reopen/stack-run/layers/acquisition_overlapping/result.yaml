policy:
  slowdown_dist: 165.2701667034894
  slowdown_factor: 0.825734320702744
  capture_angle: 4.16542381023487
  capture_dist: 130.56366512787093
  turn_cutoff: 104.74183665203866
  gait.front_body_height: 11.702457746989404
  gait.rear_body_height: 11.039077549852593
task: "ball_acquisition"
layer: "acquisition_overlapping"
learner: "policy_gradient"
score: 0.12
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 45669.1999999723
seed: 1
