policy:
  slowdown_dist: 200.82854319999998
  slowdown_factor: 0.9030932760000001
  capture_angle: 16.4897316
  capture_dist: 126.3152632
  turn_cutoff: 85.60481200000001
task: "ball_acquisition"
layer: "acquisition"
learner: "nelder_mead"
score: 0.08
score_unit: "success rate"
final_trials: 100
iterations: 26
trials: 856
robot_seconds: 23741.2719999724
seed: 3
