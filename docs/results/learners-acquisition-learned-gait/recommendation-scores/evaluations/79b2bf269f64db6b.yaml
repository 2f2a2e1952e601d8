policy:
  slowdown_dist: 863.7458269767442
  slowdown_factor: 0.41881599048942186
  capture_angle: 20.72750042581638
  capture_dist: 160.2560289393203
  turn_cutoff: 31.48593531092478
