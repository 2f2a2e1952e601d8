policy:
  slowdown_dist: 199.0156800000001
  slowdown_factor: 0.8188159999999998
  capture_angle: 24.107839999999996
  capture_dist: 128.21567999999996
  turn_cutoff: 73.27168
