policy:
  slowdown_dist: 218.23308960021467
  slowdown_factor: 0.8760264430322818
  capture_angle: 30.736778906944412
  capture_dist: 100.89703715801944
  turn_cutoff: 97.43694749496335
task: "ball_acquisition"
layer: "acquisition"
learner: "genetic"
score: 0.07
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 28758.959999925937
seed: 5
