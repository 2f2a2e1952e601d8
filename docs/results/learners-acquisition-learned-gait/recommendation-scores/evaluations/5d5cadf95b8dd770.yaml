policy:
  slowdown_dist: 783.4957206714928
  slowdown_factor: 0.5253061505313696
  capture_angle: 22.93316011972195
  capture_dist: 451.6630647923286
  turn_cutoff: 141.32219513631532
