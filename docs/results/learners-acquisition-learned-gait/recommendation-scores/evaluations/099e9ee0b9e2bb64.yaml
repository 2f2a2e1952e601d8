policy:
  slowdown_dist: 196.025895624926
  slowdown_factor: 0.8207010926057215
  capture_angle: 24.808134120642546
  capture_dist: 125.13045725296632
  turn_cutoff: 75.20978219082554
