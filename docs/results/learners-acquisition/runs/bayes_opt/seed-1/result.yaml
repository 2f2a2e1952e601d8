policy:
  slowdown_dist: 90.7134970089388
  slowdown_factor: 0.8770538233367777
  capture_angle: 9.192501459523358
  capture_dist: 128.97891772186352
  turn_cutoff: 69.90461258186478
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.22
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 17718.11200000866
seed: 1
