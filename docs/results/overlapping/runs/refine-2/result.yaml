policy:
  gait.front_body_height: 9.7082469682506
  gait.rear_body_height: 10.72782975649329
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.65
score_unit: "success rate"
final_trials: 100
iterations: 5
trials: 580
robot_seconds: 6434.928000001513
seed: 2
