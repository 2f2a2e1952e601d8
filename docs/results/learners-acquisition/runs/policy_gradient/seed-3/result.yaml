policy:
  slowdown_dist: 236.09626771069082
  slowdown_factor: 0.9385994440154484
  capture_angle: 12.103621468872868
  capture_dist: 110.2575352632135
  turn_cutoff: 104.71172850304443
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.4
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 12155.080000005048
seed: 3
