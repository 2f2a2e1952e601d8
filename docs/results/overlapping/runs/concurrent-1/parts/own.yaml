policy:
  slowdown_dist: 204.15859097779446
  slowdown_factor: 0.6267870065963949
  capture_angle: 26.725307668088355
  capture_dist: 120.25186725246824
  turn_cutoff: 62.46005941732231
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
