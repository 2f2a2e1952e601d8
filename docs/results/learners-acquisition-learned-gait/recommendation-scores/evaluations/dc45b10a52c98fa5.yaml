policy:
  slowdown_dist: 625.5752033938597
  slowdown_factor: 0.45113043586768015
  capture_angle: 88.00679215994583
  capture_dist: 108.98403652548862
  turn_cutoff: 154.2317577358817
