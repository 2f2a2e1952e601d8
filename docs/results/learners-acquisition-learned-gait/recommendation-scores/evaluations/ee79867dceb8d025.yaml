policy:
  slowdown_dist: 401.06029976844326
  slowdown_factor: 0.7190237980605837
  capture_angle: 15.911042467413955
  capture_dist: 332.346493942392
  turn_cutoff: 165.97456191507808
