policy:
  slowdown_dist: 185.63157405534267
  slowdown_factor: 0.7520084463239528
  capture_angle: 11.78394963254837
  capture_dist: 95.25559384826555
  turn_cutoff: 91.58426408319458
task: "ball_acquisition"
layer: "acquisition"
learner: "genetic"
score: 0.05
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 24267.031999980256
seed: 3
