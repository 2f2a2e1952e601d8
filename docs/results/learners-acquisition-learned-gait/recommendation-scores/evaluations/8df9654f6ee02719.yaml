policy:
  slowdown_dist: 200.15176647028824
  slowdown_factor: 0.8376733042410407
  capture_angle: 15.0
  capture_dist: 102.81045774196822
  turn_cutoff: 84.01685885106261
