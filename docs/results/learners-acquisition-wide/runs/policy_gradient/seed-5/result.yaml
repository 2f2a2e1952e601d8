policy:
  slowdown_dist: 173.6827021429003
  slowdown_factor: 0.9096890205905839
  capture_angle: 42.92200603323471
  capture_dist: 174.30923842999417
  turn_cutoff: 71.08768702749929
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.11
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 20591.368000004444
seed: 5
