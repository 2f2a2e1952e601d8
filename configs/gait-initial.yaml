# The hand-tuned initial gait of the simulated ERS-7 (docs/gait.md, "The initial gait"): the
# "initial" gait of the experiments, which layer 1 learns from. A policy file (docs/policy-file.md).
policy:
  front_locus_height: 2.0
  front_locus_x: 0.5
  front_locus_y: 2.0
  rear_locus_height: 2.0
  rear_locus_x: 0.0
  rear_locus_y: -2.0
  locus_length: 6.0
  skew_multiplier: 0.5
  front_body_height: 11.0
  rear_body_height: 12.0
  locus_time: 0.5
  ground_fraction: 0.5
