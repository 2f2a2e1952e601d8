# A demonstration plan of `laylearn reproduce` (`--quick`, docs/reproduce.md): every stage of
# configs/reproduce.yaml on tiny budgets (configs/paper-quick.yaml) and evaluations of 12 trials,
# a few minutes on 2 cores. Its numbers show the pipeline working, not the paper's results.
stack: paper-quick.yaml
evaluations:
  speed_traversals: 3
  curve_trials: 12
  repeats: 5
  repeat_trials: 12
  table_trials: 12
  cross_trials: 12
  trace_trials: 6
