policy:
  slowdown_dist: 273.8548978811578
  slowdown_factor: 0.953960554268946
  capture_angle: 21.494151442909278
  capture_dist: 105.46695816697208
  turn_cutoff: 113.29836864754236
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.32
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 11855.95200000476
seed: 2
