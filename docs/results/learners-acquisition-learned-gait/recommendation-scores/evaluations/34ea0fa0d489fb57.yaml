policy:
  slowdown_dist: 195.92972941338562
  slowdown_factor: 0.7685186548252763
  capture_angle: 2.286027448660844
  capture_dist: 127.48174837576099
  turn_cutoff: 89.08044279967474
