policy:
  slowdown_dist: 203.8744705746647
  slowdown_factor: 0.7470944640585949
  capture_angle: 6.277823138961115
  capture_dist: 79.87054343849296
  turn_cutoff: 91.70650748377045
task: "ball_acquisition"
layer: "acquisition"
learner: "policy_gradient"
score: 0.19
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 17692.67200000739
seed: 5
