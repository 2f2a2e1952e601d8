policy:
  slowdown_dist: 711.7320875605711
  slowdown_factor: 0.1950710333832817
  capture_angle: 42.81159364870989
  capture_dist: 124.78960236325615
  turn_cutoff: 75.68568750490286
task: "ball_acquisition"
layer: "acquisition"
learner: "random_search"
score: 0.64
score_unit: "success rate"
final_trials: 100
iterations: 8
trials: 868
robot_seconds: 15527.928000001277
seed: 3
