policy:
  slowdown_dist: 219.81787606584192
  slowdown_factor: 0.8029916678458897
  capture_angle: 27.950754610822035
  capture_dist: 87.10499329042797
  turn_cutoff: 44.22035971396072
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.07
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 12427.880000001162
seed: 3
