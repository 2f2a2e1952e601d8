policy:
  slowdown_dist: 185.89308768282802
  slowdown_factor: 0.7531490396584017
  capture_angle: 20.163930480514306
  capture_dist: 120.06405328191734
  turn_cutoff: 96.89858351450853
