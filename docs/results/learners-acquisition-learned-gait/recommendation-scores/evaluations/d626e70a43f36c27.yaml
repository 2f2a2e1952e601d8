policy:
  slowdown_dist: 206.0
  slowdown_factor: 0.75
  capture_angle: 18.0
  capture_dist: 116.0
  turn_cutoff: 96.0
