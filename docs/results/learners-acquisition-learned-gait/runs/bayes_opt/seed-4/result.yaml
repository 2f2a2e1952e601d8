policy:
  slowdown_dist: 708.5734209109223
  slowdown_factor: 0.4350370078600113
  capture_angle: 88.36969590102343
  capture_dist: 110.75029338235483
  turn_cutoff: 144.43985307623464
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.16
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 24934.28799996951
seed: 4
