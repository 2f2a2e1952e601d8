policy:
  slowdown_dist: 557.0948293364163
  slowdown_factor: 0.32342532741485963
  capture_angle: 86.9232465302055
  capture_dist: 59.542997101358964
  turn_cutoff: 27.849017007618784
