policy:
  slowdown_dist: 715.1320011813514
  slowdown_factor: 0.389665858075825
  capture_angle: 85.43442292561622
  capture_dist: 59.786282101624245
  turn_cutoff: 169.01125471907275
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.47
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 12468.67200000237
seed: 4
