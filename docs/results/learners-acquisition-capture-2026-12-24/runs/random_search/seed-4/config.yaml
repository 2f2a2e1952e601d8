layer: acquisition
seed: 4
robots: 2
backend: {name: threads}
task:
  name: ball_acquisition
  gait: gait-learned.yaml
  mode: continuous
  time_limit_s: 60
  near_wall_mm: 200
  perception: perception.yaml
space:
  - {name: slowdown_dist, unit: mm, initial: 200, increment: 10, lower: 0, upper: 1000}
  - {name: slowdown_factor, unit: "", initial: 0.8, increment: 0.05, lower: 0, upper: 1}
  - {name: capture_angle, unit: deg, initial: 15, increment: 5, lower: 0, upper: 90}
  - {name: capture_dist, unit: mm, initial: 110, increment: 10, lower: 0, upper: 500}
  - {name: turn_cutoff, unit: deg, initial: 90, increment: 10, lower: 0, upper: 180}
learner: {name: random_search, policies_per_iteration: 8, reevaluate_best: false}
trials_per_policy: 12
budget:
  trials: 768
final_trials: 100
