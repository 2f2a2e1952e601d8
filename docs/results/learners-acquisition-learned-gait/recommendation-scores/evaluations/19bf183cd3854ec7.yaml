policy:
  slowdown_dist: 218.3822497293352
  slowdown_factor: 0.9739837278056218
  capture_angle: 15.0
  capture_dist: 80.80666982423256
  turn_cutoff: 82.27452075397706
