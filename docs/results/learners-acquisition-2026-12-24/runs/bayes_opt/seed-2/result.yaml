policy:
  slowdown_dist: 488.24816282344347
  slowdown_factor: 0.5280345596676774
  capture_angle: 12.81264103545304
  capture_dist: 385.65152351504537
  turn_cutoff: 76.2884384216899
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.25
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 15275.296000003576
seed: 2
