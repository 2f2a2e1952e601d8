policy:
  slowdown_dist: 221.8432462920727
  slowdown_factor: 0.8984331328441532
  capture_angle: 22.976591656543334
  capture_dist: 104.07112890776523
  turn_cutoff: 64.88886093121604
