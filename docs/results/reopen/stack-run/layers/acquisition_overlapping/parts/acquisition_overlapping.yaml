policy:
  slowdown_dist: 165.2701667034894
  slowdown_factor: 0.825734320702744
  capture_angle: 4.16542381023487
  capture_dist: 130.56366512787093
  turn_cutoff: 104.74183665203866
task: "ball_acquisition"
layer: "acquisition_overlapping"
part_of: "layers/acquisition_overlapping/result.yaml"
