policy:
  slowdown_dist: 578.2181072119942
  slowdown_factor: 0.5448817322604618
  capture_angle: 4.643929192759694
  capture_dist: 353.90600398928365
  turn_cutoff: 53.7605052090516
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.44
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 20022.98400000525
seed: 2
