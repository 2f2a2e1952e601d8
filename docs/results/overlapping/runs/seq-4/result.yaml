policy:
  slowdown_dist: 196.56402516572498
  slowdown_factor: 0.6234141919620669
  capture_angle: 40.10542187020276
  capture_dist: 146.19986461035194
  turn_cutoff: 82.11220024172393
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.42
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 14888.008000000193
seed: 4
