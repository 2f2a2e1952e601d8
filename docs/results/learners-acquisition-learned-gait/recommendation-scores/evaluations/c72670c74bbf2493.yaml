policy:
  slowdown_dist: 377.9381209727217
  slowdown_factor: 0.5772392679738818
  capture_angle: 12.15646962437323
  capture_dist: 127.29233883404567
  turn_cutoff: 50.79917150906263
