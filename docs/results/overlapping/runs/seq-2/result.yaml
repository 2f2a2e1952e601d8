policy:
  slowdown_dist: 175.98010511587833
  slowdown_factor: 0.7203988077096637
  capture_angle: 31.777985858141083
  capture_dist: 114.20427140706528
  turn_cutoff: 130.77365320707463
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.06
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 27641.639999992913
seed: 2
