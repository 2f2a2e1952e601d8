policy:
  slowdown_dist: 181.41001674732019
  slowdown_factor: 0.7664261615770716
  capture_angle: 39.971877732476045
  capture_dist: 121.20094544211263
  turn_cutoff: 69.10387714684086
