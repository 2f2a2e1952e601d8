policy:
  slowdown_dist: 210.0
  slowdown_factor: 0.8500000000000001
  capture_angle: 5.0
  capture_dist: 90.0
  turn_cutoff: 80.0
