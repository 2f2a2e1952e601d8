policy:
  slowdown_dist: 207.64719112901872
  slowdown_factor: 0.7979192376396216
  capture_angle: 23.57492925712544
  capture_dist: 123.7649440322337
  turn_cutoff: 83.88224709678502
