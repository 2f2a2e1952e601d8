policy:
  slowdown_dist: 288.81773356904904
  slowdown_factor: 0.5945494067275178
  capture_angle: 41.589727352303555
  capture_dist: 157.86288412066185
  turn_cutoff: 103.24052133973375
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.23
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 23124.43999996854
seed: 1
