policy:
  slowdown_dist: 237.619671452217
  slowdown_factor: 0.622730815401228
  capture_angle: 24.957795035106503
  capture_dist: 152.61576601126905
  turn_cutoff: 131.67576851972558
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
