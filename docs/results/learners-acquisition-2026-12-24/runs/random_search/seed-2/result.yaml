policy:
  slowdown_dist: 211.68232882896888
  slowdown_factor: 0.10021846891153863
  capture_angle: 48.3840392951611
  capture_dist: 139.6636148300756
  turn_cutoff: 17.100408182503614
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.57
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 14868.992000003462
seed: 2
