policy:
  slowdown_dist: 221.4303791547252
  slowdown_factor: 0.7895444225755401
  capture_angle: 22.787639849451413
  capture_dist: 129.24244484292964
  turn_cutoff: 91.23655824732845
