policy:
  gait.front_body_height: 10.291175301254217
  gait.rear_body_height: 9.85043975907707
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.74
score_unit: "success rate"
final_trials: 100
iterations: 5
trials: 580
robot_seconds: 10478.088000003316
seed: 5
