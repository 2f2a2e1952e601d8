policy:
  slowdown_dist: 557.0948293364163
  slowdown_factor: 0.32342532741485963
  capture_angle: 86.9232465302055
  capture_dist: 59.542997101358964
  turn_cutoff: 27.849017007618784
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.94
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 18636.57600000334
seed: 4
