policy:
  slowdown_dist: 189.86405286841875
  slowdown_factor: 0.7568256753833964
  capture_angle: 12.129513648204245
  capture_dist: 138.00504530882526
  turn_cutoff: 88.56796963245499
task: "ball_acquisition"
layer: "acquisition"
learner: "genetic"
score: 0.18
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 21454.519999998774
seed: 1
