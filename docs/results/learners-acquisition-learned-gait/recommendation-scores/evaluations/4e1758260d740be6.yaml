policy:
  slowdown_dist: 222.06867526370613
  slowdown_factor: 0.7763367893882884
  capture_angle: 23.06616391250511
  capture_dist: 122.94625523100737
  turn_cutoff: 93.66683680599444
