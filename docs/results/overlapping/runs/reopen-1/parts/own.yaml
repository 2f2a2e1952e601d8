policy:
  slowdown_dist: 184.75330127769567
  slowdown_factor: 0.6403070691897654
  capture_angle: 30.127696305850577
  capture_dist: 167.58536398204495
  turn_cutoff: 119.01523578391964
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
