policy:
  slowdown_dist: 201.34383772632106
  slowdown_factor: 0.915381082753435
  capture_angle: 20.666504540909255
  capture_dist: 104.80471346321262
  turn_cutoff: 86.39506456700822
  gait.front_body_height: 10.66315529276536
  gait.rear_body_height: 9.918749731601267
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 1.3783593582237046
score_unit: "success rate + 0.002 x mm/s (gait)"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 16023.848000000782
seed: 3
