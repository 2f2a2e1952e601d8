policy:
  slowdown_dist: 207.318787514203
  slowdown_factor: 0.6316366116157892
  capture_angle: 10.503384333716621
  capture_dist: 170.99176493021199
  turn_cutoff: 69.094846220948
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.27
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 15600.776000003196
seed: 2
