policy:
  gait.front_body_height: 11.553633569016382
  gait.rear_body_height: 10.115771320663736
task: "ball_acquisition"
layer: "acquisition_A"
learner: "policy_gradient"
score: 0.9
score_unit: "success rate"
final_trials: 100
iterations: 5
trials: 580
robot_seconds: 4960.792000000452
seed: 3
