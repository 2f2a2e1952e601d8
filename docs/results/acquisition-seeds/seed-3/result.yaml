policy:
  slowdown_dist: 181.41001674732019
  slowdown_factor: 0.889589822436679
  capture_angle: 47.638396512475325
  capture_dist: 111.30286767420064
  turn_cutoff: 68.04927991563225
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.35
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 21259.752000005694
seed: 3
