policy:
  slowdown_dist: 198.75396022698695
  slowdown_factor: 0.7685186548252763
  capture_angle: 19.699543230098307
  capture_dist: 122.51005975795519
  turn_cutoff: 93.4131677133844
task: "ball_acquisition"
layer: "acquisition"
learner: "genetic"
score: 0.29
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 22236.143999985507
seed: 4
