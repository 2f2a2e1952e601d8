policy:
  slowdown_dist: 201.34383772632106
  slowdown_factor: 0.915381082753435
  capture_angle: 20.666504540909255
  capture_dist: 104.80471346321262
  turn_cutoff: 86.39506456700822
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
