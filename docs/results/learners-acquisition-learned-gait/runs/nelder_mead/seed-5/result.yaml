policy:
  slowdown_dist: 193.10274905600008
  slowdown_factor: 0.8083888671999997
  capture_angle: 21.767694527999993
  capture_dist: 136.97538905600004
  turn_cutoff: 76.18606425599997
task: "ball_acquisition"
layer: "acquisition"
learner: "nelder_mead"
score: 0.24
score_unit: "success rate"
final_trials: 100
iterations: 30
trials: 868
robot_seconds: 17277.928000006224
seed: 5
