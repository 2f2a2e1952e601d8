policy:
  slowdown_dist: 185.63157405534267
  slowdown_factor: 0.8
  capture_angle: 15.0
  capture_dist: 111.59379304157946
  turn_cutoff: 90.0
