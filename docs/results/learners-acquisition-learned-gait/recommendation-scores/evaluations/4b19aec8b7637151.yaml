policy:
  slowdown_dist: 206.77246595903148
  slowdown_factor: 0.8929248554303393
  capture_angle: 10.48476676488135
  capture_dist: 82.1949360658683
  turn_cutoff: 90.64489920709136
