policy:
  slowdown_dist: 208.31599999999997
  slowdown_factor: 0.84158
  capture_angle: 17.538000000000004
  capture_dist: 119.916
  turn_cutoff: 84.06
