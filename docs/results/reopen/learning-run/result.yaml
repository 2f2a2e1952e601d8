policy:
  slowdown_dist: 203.1446486617203
  slowdown_factor: 0.881138702458845
  capture_angle: 22.407291693247362
  capture_dist: 113.6483458064507
  turn_cutoff: 98.33351067287448
  gait.front_body_height: 10.011178257154306
  gait.rear_body_height: 10.376065523370102
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.53
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 14517.064000000966
seed: 1
