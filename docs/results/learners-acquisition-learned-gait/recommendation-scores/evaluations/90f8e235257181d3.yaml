policy:
  slowdown_dist: 221.8432462920727
  slowdown_factor: 0.8308606699924185
  capture_angle: 15.60505025453592
  capture_dist: 104.07112890776523
  turn_cutoff: 64.88886093121604
