policy:
  slowdown_dist: 197.49582913040422
  slowdown_factor: 0.48596301595718483
  capture_angle: 49.21186588432287
  capture_dist: 181.74793973090868
  turn_cutoff: 27.700328826792852
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.31
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 18722.04800000672
seed: 4
