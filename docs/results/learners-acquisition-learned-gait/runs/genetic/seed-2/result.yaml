policy:
  slowdown_dist: 200.15176647028824
  slowdown_factor: 0.8376733042410407
  capture_angle: 15
  capture_dist: 112.4829530135746
  turn_cutoff: 84.01685885106261
task: "ball_acquisition"
layer: "acquisition"
learner: "genetic"
score: 0.23
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 23447.455999987862
seed: 2
