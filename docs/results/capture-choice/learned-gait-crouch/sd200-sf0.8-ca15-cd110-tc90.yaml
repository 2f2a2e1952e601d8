policy:
  slowdown_dist: 200.0
  slowdown_factor: 0.8
  capture_angle: 15.0
  capture_dist: 110.0
  turn_cutoff: 90.0
