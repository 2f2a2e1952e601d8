# A two-layer stack of this example's own task and learner (docs/library.md): the bottom layer
# learns a throw that lands 5 m away; the top layer, handed the bottom's frozen throw, learns the
# small correction that carries it to 8 m.
seed: 7
robots: 2
layers:
  - name: near
    task: {name: throw_at_target, target_m: 5, angle_sd_deg: 1, speed_sd: 0.1}
    space:
      - {name: angle, unit: deg, initial: 30, increment: 2, lower: 10, upper: 80}
      - {name: speed, unit: m/s, initial: 5, increment: 0.25, lower: 1, upper: 15}
    learner: {name: one_plus_one, step: 2}
    trials_per_policy: 4
    budget: {iterations: 60}
    final_trials: 50
  - name: far
    uses: [near]                 # near's result.yaml becomes the task's `lower:` setting
    task: {name: throw_at_target, target_m: 8, angle_sd_deg: 1, speed_sd: 0.1}
    space:                       # a correction to near's throw
      - {name: angle, unit: deg, initial: 0, increment: 1, lower: -10, upper: 10}
      - {name: speed, unit: m/s, initial: 0, increment: 0.25, lower: -4, upper: 4}
    learner: {name: one_plus_one, step: 2}
    trials_per_policy: 4
    budget: {iterations: 60}
    final_trials: 50
