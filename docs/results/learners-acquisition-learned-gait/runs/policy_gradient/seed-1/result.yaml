policy:
  slowdown_dist: 218.3822497293352
  slowdown_factor: 0.7834432794274685
  capture_angle: 15.890038094638701
  capture_dist: 74.09029866938026
  turn_cutoff: 93.60314505023167
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.2
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 29930.1439999702
seed: 1
