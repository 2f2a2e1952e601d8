policy:
  slowdown_dist: 201.35449165335518
  slowdown_factor: 0.8860236636126092
  capture_angle: 16.23139800469165
  capture_dist: 83.28847202226393
  turn_cutoff: 51.474653025371374
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
