policy:
  slowdown_dist: 211.68232882896888
  slowdown_factor: 0.10021846891153863
  capture_angle: 48.3840392951611
  capture_dist: 139.6636148300756
  turn_cutoff: 17.100408182503614
