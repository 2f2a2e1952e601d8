policy:
  slowdown_dist: 194.0005826721009
  slowdown_factor: 0.5996639367404586
  capture_angle: 19.020726123171617
  capture_dist: 117.51430311082775
  turn_cutoff: 117.85462527017933
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
