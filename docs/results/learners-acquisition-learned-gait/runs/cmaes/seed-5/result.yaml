policy:
  slowdown_dist: 189.13501964430455
  slowdown_factor: 0.8333784515319694
  capture_angle: 4.562637694648234
  capture_dist: 114.8106544723109
  turn_cutoff: 96.23682162710652
task: "ball_acquisition"
layer: "acquisition"
learner: "cmaes"
score: 0.09
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 28868.375999955628
seed: 5
