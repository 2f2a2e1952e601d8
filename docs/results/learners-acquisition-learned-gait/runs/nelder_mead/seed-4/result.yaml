policy:
  slowdown_dist: 206.85131535616006
  slowdown_factor: 0.7260568785279998
  capture_angle: 22.307884046079995
  capture_dist: 118.16786281216001
  turn_cutoff: 80.44418322176
task: "ball_acquisition"
layer: "acquisition"
learner: "nelder_mead"
score: 0.29
score_unit: "success rate"
final_trials: 100
iterations: 33
trials: 868
robot_seconds: 16737.568000008436
seed: 4
