policy:
  slowdown_dist: 190.0
  slowdown_factor: 0.75
  capture_angle: 25.0
  capture_dist: 130.0
  turn_cutoff: 80.0
