policy:
  slowdown_dist: 199.54474457912633
  slowdown_factor: 0.7291207693326517
  capture_angle: 17.408151178422585
  capture_dist: 93.72715107709216
  turn_cutoff: 79.01326230713482
