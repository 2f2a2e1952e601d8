policy:
  slowdown_dist: 203.30241985316664
  slowdown_factor: 0.7729625282357646
  capture_angle: 20.87351998552759
  capture_dist: 149.78227340372115
  turn_cutoff: 77.76612945355636
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.4
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 22973.5200000084
seed: 3
