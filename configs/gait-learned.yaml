# The gait learned by configs/gait.yaml, seed 1 (docs/results/gait.md): layer 1's frozen result,
# the "learned gait" the acquisition layer walks on. A copy of docs/results/gait-run/result.yaml.
policy:
  front_locus_height: 4
  front_locus_x: 1.9557989899327675
  front_locus_y: 1.5895221289538717
  rear_locus_height: 1.841576409622522
  rear_locus_x: 0.9995253656601776
  rear_locus_y: -3.300110383182096
  locus_length: 6.374564009297029
  skew_multiplier: 0.3574992875304484
  front_body_height: 11.111266133704351
  rear_body_height: 10.435984324161076
  locus_time: 0.42150705127149346
  ground_fraction: 0.3997120417253912
task: "gait_traversal"
layer: "gait"
learner: "policy_gradient"
score: 378.58504063818145
score_unit: "mm/s"
final_trials: 30
iterations: 23
trials: 1065
robot_seconds: 13906.260000001634
seed: 1
