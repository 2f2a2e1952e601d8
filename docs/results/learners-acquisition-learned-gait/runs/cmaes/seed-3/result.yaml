policy:
  slowdown_dist: 183.34188566658162
  slowdown_factor: 0.6858743895348088
  capture_angle: 12.600103860982282
  capture_dist: 126.7176387310454
  turn_cutoff: 89.85021756641535
task: "ball_acquisition"
layer: "acquisition"
learner: "cmaes"
score: 0.3
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 25087.575999994402
seed: 3
