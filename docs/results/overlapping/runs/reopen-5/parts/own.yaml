policy:
  slowdown_dist: 220.33362283286417
  slowdown_factor: 0.5975675695315494
  capture_angle: 19.0633072309776
  capture_dist: 73.10848371578044
  turn_cutoff: 85.78224951722108
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
