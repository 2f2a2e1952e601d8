policy:
  slowdown_dist: 198.3822497293352
  slowdown_factor: 0.8980580675690921
  capture_angle: 15.0
  capture_dist: 93.82249729335192
  turn_cutoff: 82.27452075397706
