policy:
  slowdown_dist: 503.1669488232345
  slowdown_factor: 0.15490872755130006
  capture_angle: 24.083175586975656
  capture_dist: 146.58755858221238
  turn_cutoff: 112.59940341662016
task: "ball_acquisition"
layer: "acquisition"
learner: "bayes_opt"
score: 0.91
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 15408.832000005603
seed: 1
