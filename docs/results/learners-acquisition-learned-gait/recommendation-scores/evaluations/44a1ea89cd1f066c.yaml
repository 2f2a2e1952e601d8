policy:
  slowdown_dist: 751.0190126864835
  slowdown_factor: 0.5883286079160268
  capture_angle: 28.5681756477307
  capture_dist: 436.4757447248163
  turn_cutoff: 173.24652482274325
