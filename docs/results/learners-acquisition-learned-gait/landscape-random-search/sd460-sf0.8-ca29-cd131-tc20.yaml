policy:
  slowdown_dist: 460.0
  slowdown_factor: 0.8
  capture_angle: 29.0
  capture_dist: 131.0
  turn_cutoff: 20.0
