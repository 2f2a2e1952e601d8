policy:
  slowdown_dist: 184.75330127769567
  slowdown_factor: 0.6403070691897654
  capture_angle: 30.127696305850577
  capture_dist: 167.58536398204495
  turn_cutoff: 119.01523578391964
  gait.front_body_height: 11.559181495280832
  gait.rear_body_height: 10.672638628225132
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.58
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 13189.3919999991
seed: 1
