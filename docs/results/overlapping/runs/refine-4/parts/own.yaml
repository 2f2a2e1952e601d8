policy:
  slowdown_dist: 196.56402516572498
  slowdown_factor: 0.6234141919620669
  capture_angle: 40.10542187020276
  capture_dist: 146.19986461035194
  turn_cutoff: 82.11220024172393
task: "ball_acquisition"
layer: "acquisition_A"
part_of: "result.yaml"
