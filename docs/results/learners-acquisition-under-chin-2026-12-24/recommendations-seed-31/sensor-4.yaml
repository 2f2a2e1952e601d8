policy:
  slowdown_dist: 547.683745362984
  slowdown_factor: 0.09271109427488122
  capture_angle: 16.039646683892325
  capture_dist: 129.32312949436798
  turn_cutoff: 145.3812420138401
