policy:
  slowdown_dist: 213.44079700350798
  slowdown_factor: 0.6766897368685144
  capture_angle: 36.168591828639514
  capture_dist: 103.4430889836934
  turn_cutoff: 43.57347392149234
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
