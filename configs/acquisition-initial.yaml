# The hand-tuned initial ball-acquisition policy (Fidelman & Stone, Table III; facts.md
# section 4). A policy file (docs/policy-file.md) over configs/acquisition-space.yaml.
policy:
  slowdown_dist: 200
  slowdown_factor: 0.8
  capture_angle: 15
  capture_dist: 110
  turn_cutoff: 90
