policy:
  slowdown_dist: 977.9063386974401
  slowdown_factor: 0.20676592329451127
  capture_angle: 54.51319048031759
  capture_dist: 54.729584983827685
  turn_cutoff: 93.91510077237001
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.99
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 16470.304000001997
seed: 1
