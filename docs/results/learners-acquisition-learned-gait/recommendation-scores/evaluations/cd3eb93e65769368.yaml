policy:
  slowdown_dist: 202.8
  slowdown_factor: 0.8140000000000001
  capture_angle: 20.4
  capture_dist: 112.8
  turn_cutoff: 88.0
