policy:
  slowdown_dist: 955.0541781403615
  slowdown_factor: 0.6484526491412116
  capture_angle: 73.41999843197988
  capture_dist: 105.17621257253549
  turn_cutoff: 131.12877128034833
