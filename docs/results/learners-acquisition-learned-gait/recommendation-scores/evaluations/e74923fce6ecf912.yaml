policy:
  slowdown_dist: 201.34717280848866
  slowdown_factor: 0.773374671350158
  capture_angle: 41.08622009618222
  capture_dist: 127.70198767184188
  turn_cutoff: 50.503449797829546
