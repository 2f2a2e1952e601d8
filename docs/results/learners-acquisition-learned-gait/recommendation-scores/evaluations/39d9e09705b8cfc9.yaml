policy:
  slowdown_dist: 200.0
  slowdown_factor: 0.75
  capture_angle: 10.0
  capture_dist: 120.0
  turn_cutoff: 90.0
