policy:
  slowdown_dist: 200.0
  slowdown_factor: 0.8500000000000001
  capture_angle: 10.0
  capture_dist: 80.0
  turn_cutoff: 70.0
