policy:
  slowdown_dist: 459.9586881359591
  slowdown_factor: 0.362194890038013
  capture_angle: 29.15797484346319
  capture_dist: 131.38584108504543
  turn_cutoff: 19.883885598609428
