policy:
  gait.front_body_height: 10.73288626551729
  gait.rear_body_height: 10.650001553892844
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.61
score_unit: "success rate"
final_trials: 100
iterations: 5
trials: 580
robot_seconds: 7966.080000000568
seed: 1
