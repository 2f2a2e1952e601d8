policy:
  slowdown_dist: 183.64719933374863
  slowdown_factor: 0.7974323948973485
  capture_angle: 12.129513648204245
  capture_dist: 127.34119185728397
  turn_cutoff: 87.02332286853898
