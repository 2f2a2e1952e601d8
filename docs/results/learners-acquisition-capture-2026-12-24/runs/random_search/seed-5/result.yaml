policy:
  slowdown_dist: 377.9381209727217
  slowdown_factor: 0.5772392679738818
  capture_angle: 12.15646962437323
  capture_dist: 127.29233883404567
  turn_cutoff: 50.79917150906263
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.88
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 14886.384000002014
seed: 5
