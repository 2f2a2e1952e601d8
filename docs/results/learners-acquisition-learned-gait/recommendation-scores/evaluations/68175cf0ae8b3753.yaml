policy:
  slowdown_dist: 195.12092292743935
  slowdown_factor: 0.7628372850040825
  capture_angle: 15.0
  capture_dist: 113.34410779135455
  turn_cutoff: 90.0
