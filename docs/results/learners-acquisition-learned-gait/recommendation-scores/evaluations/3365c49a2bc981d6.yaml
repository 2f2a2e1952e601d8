policy:
  slowdown_dist: 678.1911972665472
  slowdown_factor: 0.418052612817416
  capture_angle: 90.0
  capture_dist: 107.15081362125238
  turn_cutoff: 145.5773079706391
