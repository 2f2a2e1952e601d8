policy:
  slowdown_dist: 977.9063386974401
  slowdown_factor: 0.20676592329451127
  capture_angle: 54.51319048031759
  capture_dist: 54.729584983827685
  turn_cutoff: 93.91510077237001
