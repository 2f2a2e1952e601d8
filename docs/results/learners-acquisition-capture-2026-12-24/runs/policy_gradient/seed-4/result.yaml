policy:
  slowdown_dist: 234.83677889281864
  slowdown_factor: 0.6277815135014055
  capture_angle: 15.729626152160817
  capture_dist: 117.5979278023966
  turn_cutoff: 42.30754352169404
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.92
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 12201.3200000022
seed: 4
