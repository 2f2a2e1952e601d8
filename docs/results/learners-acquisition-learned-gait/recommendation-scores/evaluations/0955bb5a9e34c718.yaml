policy:
  slowdown_dist: 195.99107898819483
  slowdown_factor: 0.7979192376396216
  capture_angle: 36.24239661635068
  capture_dist: 136.60727129391182
  turn_cutoff: 72.69237944159408
