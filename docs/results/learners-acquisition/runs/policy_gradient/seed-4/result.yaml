policy:
  slowdown_dist: 214.78166494632052
  slowdown_factor: 0.9089429361760322
  capture_angle: 22.584784073102494
  capture_dist: 123.4486591110187
  turn_cutoff: 92.2958602300914
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.3
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 11420.16000000389
seed: 4
