policy:
  slowdown_dist: 198.11748711381475
  slowdown_factor: 0.7705609729094932
  capture_angle: 18.00366514611476
  capture_dist: 124.73730004840282
  turn_cutoff: 90.00777932731684
