policy:
  slowdown_dist: 201.34717280848866
  slowdown_factor: 0.773374671350158
  capture_angle: 41.08622009618222
  capture_dist: 127.70198767184188
  turn_cutoff: 50.503449797829546
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.56
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 15391.50400000549
seed: 4
