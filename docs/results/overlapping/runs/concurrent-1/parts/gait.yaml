policy:
  front_locus_height: 1.5009171472590532
  front_locus_x: 1.648270245425327
  front_locus_y: 1.6838934965282166
  rear_locus_height: 1.506790760968547
  rear_locus_x: 0.5818446585633252
  rear_locus_y: -1.641512027088647
  locus_length: 6.9842748368355965
  skew_multiplier: 0.49491305280052234
  front_body_height: 10.883023175764222
  rear_body_height: 10.454925366753121
  locus_time: 0.40610099686073586
  ground_fraction: 0.3727679812145509
setting: "gait"
refined_by: "acquisition_A"
part_of: "result.yaml"
original: "docs/results/reproduction/layers/gait_A/result.yaml"
