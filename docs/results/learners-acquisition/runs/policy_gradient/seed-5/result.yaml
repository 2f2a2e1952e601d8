policy:
  slowdown_dist: 196.95107393734617
  slowdown_factor: 0.9088139795321651
  capture_angle: 16.81742887146629
  capture_dist: 105.58410641385137
  turn_cutoff: 112.56701483906924
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.36
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 12256.784000004838
seed: 5
