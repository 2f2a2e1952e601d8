policy:
  slowdown_dist: 220.0
  slowdown_factor: 0.8500000000000001
  capture_angle: 25.0
  capture_dist: 120.0
  turn_cutoff: 80.0
