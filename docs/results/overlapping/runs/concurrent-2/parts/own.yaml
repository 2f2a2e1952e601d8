policy:
  slowdown_dist: 240.57217452724728
  slowdown_factor: 0.6651554616562098
  capture_angle: 27.80304238217315
  capture_dist: 121.66749844580848
  turn_cutoff: 76.90557151615712
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
