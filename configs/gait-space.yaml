# The 12 gait parameters of Kohl & Stone's trot on the simulated ERS-7 (docs/gait.md), in their
# units (cm, s). `initial` is the hand-tuned ERS-7 gait of configs/gait-initial.yaml; the
# increments are Kohl & Stone's (0.35 cm, 0.016 s, 0.05 for the ground fraction) except the skew
# multiplier's, whose meaning here differs (docs/gait.md, "Increments"); the bounds are chosen
# (not measured on a robot) to keep loci mostly inside what the ERS-7's legs reach.
# Every gait file (--gait FILE) is checked against these bounds.
- {name: front_locus_height, unit: cm, initial: 2.0,  increment: 0.35, lower: 0.5, upper: 4.0}
- {name: front_locus_x,      unit: cm, initial: 0.5,  increment: 0.35, lower: -2.0, upper: 3.0}
- {name: front_locus_y,      unit: cm, initial: 2.0,  increment: 0.35, lower: -3.0, upper: 5.0}
- {name: rear_locus_height,  unit: cm, initial: 2.0,  increment: 0.35, lower: 0.5, upper: 4.0}
- {name: rear_locus_x,       unit: cm, initial: 0.0,  increment: 0.35, lower: -2.0, upper: 3.0}
- {name: rear_locus_y,       unit: cm, initial: -2.0, increment: 0.35, lower: -5.0, upper: 3.0}
- {name: locus_length,       unit: cm, initial: 6.0,  increment: 0.35, lower: 0.0, upper: 10.0}
- {name: skew_multiplier,    unit: "", initial: 0.5,  increment: 0.05, lower: 0.0, upper: 1.5}
- {name: front_body_height,  unit: cm, initial: 11.0, increment: 0.35, lower: 8.0, upper: 13.0}
- {name: rear_body_height,   unit: cm, initial: 12.0, increment: 0.35, lower: 8.0, upper: 13.0}
- {name: locus_time,         unit: s,  initial: 0.5,  increment: 0.016, lower: 0.25, upper: 1.5}
- {name: ground_fraction,    unit: "", initial: 0.5,  increment: 0.05, lower: 0.2, upper: 0.8}
