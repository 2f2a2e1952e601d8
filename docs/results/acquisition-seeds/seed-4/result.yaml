policy:
  slowdown_dist: 214.5276209348674
  slowdown_factor: 0.8601942232237793
  capture_angle: 34.16648482983338
  capture_dist: 127.70198767184188
  turn_cutoff: 45.231270547278044
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.52
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 17935.4240000056
seed: 4
