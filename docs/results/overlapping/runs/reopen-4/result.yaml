policy:
  slowdown_dist: 237.619671452217
  slowdown_factor: 0.622730815401228
  capture_angle: 24.957795035106503
  capture_dist: 152.61576601126905
  turn_cutoff: 131.67576851972558
  gait.front_body_height: 11.410819200332105
  gait.rear_body_height: 11.080348186816218
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.6
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 11216.639999999841
seed: 4
