policy:
  slowdown_dist: 175.98010511587833
  slowdown_factor: 0.7203988077096637
  capture_angle: 31.777985858141083
  capture_dist: 114.20427140706528
  turn_cutoff: 130.77365320707463
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
