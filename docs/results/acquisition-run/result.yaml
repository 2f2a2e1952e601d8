policy:
  slowdown_dist: 247.8637538301394
  slowdown_factor: 0.6985451868567465
  capture_angle: 0.3486846316761607
  capture_dist: 121.16042655552728
  turn_cutoff: 79.85149420936524
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.76
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 26081.17600000554
seed: 1
