policy:
  slowdown_dist: 245.31798267894135
  slowdown_factor: 0.25255501049185625
  capture_angle: 76.8634772629776
  capture_dist: 71.18048245235038
  turn_cutoff: 10.254804245872808
