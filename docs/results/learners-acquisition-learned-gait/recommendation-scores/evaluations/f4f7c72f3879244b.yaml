policy:
  slowdown_dist: 195.98023530357722
  slowdown_factor: 0.6252262956422701
  capture_angle: 10.059939831244492
  capture_dist: 80.89172657360628
  turn_cutoff: 119.91287320568668
