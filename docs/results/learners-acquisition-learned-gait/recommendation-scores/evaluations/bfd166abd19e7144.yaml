policy:
  slowdown_dist: 217.78139790905334
  slowdown_factor: 0.8141259494653852
  capture_angle: 14.169809162878385
  capture_dist: 136.2230531771529
  turn_cutoff: 89.20708409561017
