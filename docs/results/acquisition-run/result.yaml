policy:
  slowdown_dist: 239.60721600419282
  slowdown_factor: 0.6703976913843327
  capture_angle: 7.393237817192631
  capture_dist: 121.54669724054153
  turn_cutoff: 79.70778299294312
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.7
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 33288.999999979846
seed: 1
