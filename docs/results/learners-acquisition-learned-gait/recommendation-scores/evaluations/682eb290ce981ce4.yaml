policy:
  slowdown_dist: 189.86405286841875
  slowdown_factor: 0.7568256753833964
  capture_angle: 12.52509038656282
  capture_dist: 138.00504530882526
  turn_cutoff: 87.02332286853898
