policy:
  slowdown_dist: 220.2419920808465
  slowdown_factor: 0.5088018689659152
  capture_angle: 20.29242215210577
  capture_dist: 125.5990423518785
  turn_cutoff: 123.85427145924697
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.44
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 16857.68799999973
seed: 3
