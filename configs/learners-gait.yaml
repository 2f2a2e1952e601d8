# Per-learner settings for `laylearn compare --learners-config` on the gait layer
# (configs/gait.yaml): every learner with a batch asks Kohl & Stone's t = 15 policies per
# iteration, so one iteration is one batch of 45 traversals for the same robots whatever the
# learner, and 1035 traversals are 23 iterations, as in their runs. Nelder-Mead has no batch size
# (its steps ask 1 to n+1 policies). Settings not named keep the learner's defaults
# (docs/learners.md).
- {name: hill_climb, policies_per_iteration: 15}
- {name: genetic, policies_per_iteration: 15}
- {name: cmaes, policies_per_iteration: 15}
- {name: bayes_opt, policies_per_iteration: 15}
- {name: random_search, policies_per_iteration: 15}
