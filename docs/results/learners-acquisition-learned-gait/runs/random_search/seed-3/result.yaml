policy:
  slowdown_dist: 459.9586881359591
  slowdown_factor: 0.362194890038013
  capture_angle: 29.15797484346319
  capture_dist: 131.38584108504543
  turn_cutoff: 19.883885598609428
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.8
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 21531.032000007268
seed: 3
