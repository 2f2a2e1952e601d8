policy:
  slowdown_dist: 548.0
  slowdown_factor: 0.093
  capture_angle: 16.0
  capture_dist: 129.0
  turn_cutoff: 145.0
