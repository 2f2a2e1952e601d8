policy:
  slowdown_dist: 205.2944
  slowdown_factor: 0.73452
  capture_angle: 17.7672
  capture_dist: 120.3344
  turn_cutoff: 91.5984
