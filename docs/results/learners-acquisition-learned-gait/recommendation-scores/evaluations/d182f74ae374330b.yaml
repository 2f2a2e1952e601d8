policy:
  slowdown_dist: 210.0
  slowdown_factor: 0.8500000000000001
  capture_angle: 25.0
  capture_dist: 110.0
  turn_cutoff: 90.0
