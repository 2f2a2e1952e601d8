policy:
  slowdown_dist: 220.2419920808465
  slowdown_factor: 0.5088018689659152
  capture_angle: 20.29242215210577
  capture_dist: 125.5990423518785
  turn_cutoff: 123.85427145924697
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
