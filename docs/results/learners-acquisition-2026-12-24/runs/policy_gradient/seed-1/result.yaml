policy:
  slowdown_dist: 194.49361181902145
  slowdown_factor: 0.6355465093309975
  capture_angle: 20.01812311845816
  capture_dist: 80.42505183949018
  turn_cutoff: 76.40180266333337
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.2
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 18193.49600000532
seed: 1
