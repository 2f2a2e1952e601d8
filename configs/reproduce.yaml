# The plan of `laylearn reproduce` (docs/reproduce.md): Fidelman & Stone (2004), Tables III and IV
# and Fig. 5, with the paper's evaluation sizes (facts.md section 4).
#   laylearn reproduce --out runs/reproduce [--robots R] [--seed S] [--resume]
# The stack (gait, then acquisition on the learned gait) is learned three times, as gaits A, B
# and C; seed and robots are the stack file's unless --seed / --robots are given.
stack: paper.yaml              # relative to this file
evaluations:
  speed_traversals: 30         # fresh traversals timing each learned gait and the initial gait
  curve_trials: 100            # Fig. 5: each iteration's base policy on gait A, 100 trials
  repeats: 5                   # gait A's initial and best policy: five evaluations ...
  repeat_trials: 100           # ... of 100 trials each (Table III's 500 trials for gait A)
  table_trials: 100            # gaits B and C: initial and best policy, 100 trials each
  cross_trials: 100            # Table IV: gait A's best policy on gaits B and C
  trace_trials: 12             # traced trials of gait A's best policy (replay.html)
