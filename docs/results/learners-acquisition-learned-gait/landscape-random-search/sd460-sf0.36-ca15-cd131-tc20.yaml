policy:
  slowdown_dist: 460.0
  slowdown_factor: 0.36
  capture_angle: 15.0
  capture_dist: 131.0
  turn_cutoff: 20.0
