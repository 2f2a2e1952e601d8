policy:
  slowdown_dist: 220.33362283286417
  slowdown_factor: 0.5975675695315494
  capture_angle: 19.0633072309776
  capture_dist: 73.10848371578044
  turn_cutoff: 85.78224951722108
  gait.front_body_height: 10.529323833079555
  gait.rear_body_height: 10.448435998932094
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.9
score_unit: "success rate"
final_trials: 100
iterations: 10
trials: 1060
robot_seconds: 13701.48000000212
seed: 5
