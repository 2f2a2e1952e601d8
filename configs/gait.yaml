# Layer 1 of Fidelman & Stone 2004: Kohl & Stone's gait learning on the simulated ERS-7
# (facts.md sections 2 and 5; docs/gait.md, docs/gait-traversal.md).
#   laylearn learn configs/gait.yaml --out runs/gait
# The policy gradient with t = 15 random perturbations per iteration (Kohl & Stone's gait runs
# evaluated perturbations only, no base), eta = 2, each policy timed over 3 traversals between a
# pair of landmarks, 23 iterations = 1035 traversals, 3 robots at once.
layer: gait
seed: 1
robots: 3
task:
  name: gait_traversal
  timed_distance_mm: 1600    # timed between y = -800 and +800 mm, after a 300 mm run-up
  turnaround_mm: 1100
  time_limit_s: 25
space_file: gait-space.yaml  # the 12 parameters, the hand-tuned initial gait, the increments
learner:
  name: policy_gradient
  policies_per_iteration: 15
  step_size: 2
  include_base: false
  step_convention: per_increment
trials_per_policy: 3
budget: {iterations: 23}
final_trials: 30
