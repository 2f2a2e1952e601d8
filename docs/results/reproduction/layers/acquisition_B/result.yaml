policy:
  slowdown_dist: 175.55555555555554
  slowdown_factor: 0.7666666666666667
  capture_angle: 24.99144640669674
  capture_dist: 82.24788300213201
  turn_cutoff: 76.66666666666667
task: "ball_acquisition"
layer: "acquisition_B"
learner: "policy_gradient"
score: 0.01
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 49903.951999934645
seed: 1
