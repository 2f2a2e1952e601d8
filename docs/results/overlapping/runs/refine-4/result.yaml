policy:
  gait.front_body_height: 11.033345355723446
  gait.rear_body_height: 10.450680670975768
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.65
score_unit: "success rate"
final_trials: 100
iterations: 5
trials: 580
robot_seconds: 4509.712000000273
seed: 4
