policy:
  slowdown_dist: 877.3017057627727
  slowdown_factor: 0.5856762862968402
  capture_angle: 84.7657522919461
  capture_dist: 141.04360605944683
  turn_cutoff: 126.85817069980133
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.42
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 18478.240000002297
seed: 5
