policy:
  slowdown_dist: 238.04531337087266
  slowdown_factor: 0.7296405866128663
  capture_angle: 8.211483580255479
  capture_dist: 62.69042952378928
  turn_cutoff: 95.71496658077747
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.93
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 19450.16000000626
seed: 1
