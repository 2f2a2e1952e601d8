policy:
  slowdown_dist: 202.9250542752319
  slowdown_factor: 0.8341005288687005
  capture_angle: 13.850573039178204
  capture_dist: 112.2877386340867
  turn_cutoff: 84.31314499446096
task: "ball_acquisition"
layer: "acquisition"
learner: "cmaes"
score: 0.21
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 21938.103999983996
seed: 4
