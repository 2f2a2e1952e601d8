policy:
  slowdown_dist: 211.2
  slowdown_factor: 0.76
  capture_angle: 20.6
  capture_dist: 121.19999999999999
  turn_cutoff: 73.19999999999999
