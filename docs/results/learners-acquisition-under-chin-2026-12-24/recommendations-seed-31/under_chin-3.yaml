policy:
  slowdown_dist: 868.5275728298726
  slowdown_factor: 0.13346280660235832
  capture_angle: 3.9076341790497904
  capture_dist: 39.32773370605391
  turn_cutoff: 170.71815355462957
