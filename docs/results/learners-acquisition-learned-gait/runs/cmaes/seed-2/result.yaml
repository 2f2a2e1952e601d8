policy:
  slowdown_dist: 250.20340930540385
  slowdown_factor: 0.7872571648246751
  capture_angle: 26.06187045349983
  capture_dist: 125.69661633133663
  turn_cutoff: 77.34349567461238
task: "ball_acquisition"
layer: "acquisition"
learner: "cmaes"
score: 0.38
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 20766.232000007447
seed: 2
