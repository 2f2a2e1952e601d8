policy:
  slowdown_dist: 203.1446486617203
  slowdown_factor: 0.881138702458845
  capture_angle: 22.407291693247362
  capture_dist: 113.6483458064507
  turn_cutoff: 98.33351067287448
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "learning-run/result.yaml"
