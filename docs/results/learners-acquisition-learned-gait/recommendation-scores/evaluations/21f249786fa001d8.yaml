policy:
  slowdown_dist: 184.5100074159572
  slowdown_factor: 0.9119162133454415
  capture_angle: 21.772306882086756
  capture_dist: 119.36712018760348
  turn_cutoff: 83.88995942298477
