policy:
  slowdown_dist: 199.360972
  slowdown_factor: 0.7967008600000001
  capture_angle: 16.227325999999998
  capture_dist: 111.98097199999998
  turn_cutoff: 90.58225999999999
task: "ball_acquisition"
layer: "acquisition"
learner: "nelder_mead"
score: 0.24
score_unit: "success rate"
final_trials: 100
iterations: 30
trials: 868
robot_seconds: 25080.687999984577
seed: 1
