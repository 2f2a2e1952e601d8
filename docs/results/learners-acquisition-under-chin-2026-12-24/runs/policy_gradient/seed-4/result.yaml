policy:
  slowdown_dist: 199.03369753852368
  slowdown_factor: 0.745299184676892
  capture_angle: 24.501949749686382
  capture_dist: 86.88740133128371
  turn_cutoff: 30.38739164891841
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.11
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 14698.62400000087
seed: 4
