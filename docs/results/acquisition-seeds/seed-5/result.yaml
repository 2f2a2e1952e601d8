policy:
  slowdown_dist: 169.70845683074657
  slowdown_factor: 0.7413353605486381
  capture_angle: 8.38385054881817
  capture_dist: 119.60435240506678
  turn_cutoff: 141.00875969356755
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.01
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 38166.80799991971
seed: 5
