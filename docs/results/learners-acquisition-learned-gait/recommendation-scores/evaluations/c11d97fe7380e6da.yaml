policy:
  slowdown_dist: 218.3822497293352
  slowdown_factor: 0.7834432794274685
  capture_angle: 15.890038094638701
  capture_dist: 74.09029866938026
  turn_cutoff: 93.60314505023167
