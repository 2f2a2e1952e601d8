policy:
  slowdown_dist: 200.5
  slowdown_factor: 0.8025
  capture_angle: 15.25
  capture_dist: 110.5
  turn_cutoff: 92.5
