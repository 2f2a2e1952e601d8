policy:
  front_locus_height: 2.582745247847782
  front_locus_x: 1.4698468428108746
  front_locus_y: 2.7547525574865617
  rear_locus_height: 3.086641398113022
  rear_locus_x: 1.2353361588446266
  rear_locus_y: -2.703018298225066
  locus_length: 7.858395201338463
  skew_multiplier: 0.22499669395159203
  front_body_height: 11.702457746989404
  rear_body_height: 11.039077549852593
  locus_time: 0.464764646001933
  ground_fraction: 0.39139277154323115
task: "gait_traversal"
layer: "gait"
refined_by: "acquisition_overlapping"
part_of: "layers/acquisition_overlapping/result.yaml"
