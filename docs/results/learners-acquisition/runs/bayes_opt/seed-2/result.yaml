policy:
  slowdown_dist: 541.2071298003642
  slowdown_factor: 0.8260800240130521
  capture_angle: 90
  capture_dist: 104.22450560002137
  turn_cutoff: 172.125
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.13
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 23055.008000008627
seed: 2
