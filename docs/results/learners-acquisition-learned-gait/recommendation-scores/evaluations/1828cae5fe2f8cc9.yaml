policy:
  slowdown_dist: 184.86509992387732
  slowdown_factor: 0.7499265964860475
  capture_angle: 15.0
  capture_dist: 92.00686195330617
  turn_cutoff: 114.35530551583673
