policy:
  slowdown_dist: 752.1099720651827
  slowdown_factor: 0.5635196039857653
  capture_angle: 28.477550477384675
  capture_dist: 425.6474135830238
  turn_cutoff: 175.5
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.37
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 17325.20000000685
seed: 1
