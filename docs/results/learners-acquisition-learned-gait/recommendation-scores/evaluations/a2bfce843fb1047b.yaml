policy:
  slowdown_dist: 197.8835124324239
  slowdown_factor: 0.832061856520648
  capture_angle: 14.089063215670206
  capture_dist: 106.54821051973289
  turn_cutoff: 90.64489920709136
