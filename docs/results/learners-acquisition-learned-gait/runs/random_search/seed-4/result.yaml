policy:
  slowdown_dist: 234.79990204792466
  slowdown_factor: 0.4861263316734552
  capture_angle: 19.445657295455582
  capture_dist: 145.51461755413348
  turn_cutoff: 58.363096801842936
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.57
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 20648.6640000065
seed: 4
