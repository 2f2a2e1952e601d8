policy:
  slowdown_dist: 87.6199268976674
  slowdown_factor: 0.03950231621530009
  capture_angle: 43.18514195498336
  capture_dist: 47.29910723279429
  turn_cutoff: 77.62114643163494
