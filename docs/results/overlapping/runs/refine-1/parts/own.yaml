policy:
  slowdown_dist: 204.95715430863217
  slowdown_factor: 0.980926075099724
  capture_angle: 21.031787028396018
  capture_dist: 141.72005660925402
  turn_cutoff: 114.29603617752797
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
