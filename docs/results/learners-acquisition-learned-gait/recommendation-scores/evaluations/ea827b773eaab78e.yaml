policy:
  slowdown_dist: 179.95663715498748
  slowdown_factor: 0.8662768978325265
  capture_angle: 41.984092014000275
  capture_dist: 129.15949742875887
  turn_cutoff: 64.76233647639599
