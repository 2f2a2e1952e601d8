policy:
  slowdown_dist: 213.44079700350798
  slowdown_factor: 0.6766897368685144
  capture_angle: 36.168591828639514
  capture_dist: 103.4430889836934
  turn_cutoff: 43.57347392149234
  gait.front_body_height: 10.531921315155355
  gait.rear_body_height: 10.428594092742436
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.98
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 13715.344000000154
seed: 2
