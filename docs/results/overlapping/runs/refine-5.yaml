# Previous learned layer refinement on the reproduction's gait A (docs/results/overlapping.md):
# the gait's two body heights re-optimised in the acquisition task with the sequential stack's
# learned acquisition policy held (`hold:`, docs/layered-learning.md). The heights start from
# gait A's values with the gait space's increment and bounds, as in reopen.yaml. The budget,
# 5 iterations of 8 x 12 trials (580 trials with the final 100), is a choice: about half the
# acquisition layer's, spent on top of it. refine.sh writes one copy per seed with OUT/seq-5/result.yaml replaced by
# that seed's sequential result and the paths made absolute.
layer: acquisition_A
seed: 1
robots: 2
task:
  name: ball_acquisition
  mode: continuous
  time_limit_s: 60
  near_wall_mm: 200
  perception: configs/perception.yaml
  gait: docs/results/reproduction/layers/gait_A/result.yaml
  reopen: {gait: [front_body_height, rear_body_height]}
  hold: OUT/seq-5/result.yaml
space:
  - {name: gait.front_body_height, unit: cm, initial: 12.292408822466635, increment: 0.35, lower: 8, upper: 13}
  - {name: gait.rear_body_height, unit: cm, initial: 10.68101765395585, increment: 0.35, lower: 8, upper: 13}
learner:
  name: policy_gradient
  policies_per_iteration: 8
  step_size: 2
  include_base: true
  step_convention: per_increment
trials_per_policy: 12
budget:
  iterations: 5
final_trials: 100
