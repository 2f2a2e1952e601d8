policy:
  slowdown_dist: 547.683745362984
  slowdown_factor: 0.09271109427488122
  capture_angle: 16.039646683892325
  capture_dist: 129.32312949436798
  turn_cutoff: 145.3812420138401
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.86
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 18567.984000003205
seed: 4
