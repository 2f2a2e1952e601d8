policy:
  slowdown_dist: 173.01467409648356
  slowdown_factor: 0.6995557102669867
  capture_angle: 3.3702925150199947
  capture_dist: 108.49926708675484
  turn_cutoff: 123.20085295179383
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.07
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 29649.263999941642
seed: 5
