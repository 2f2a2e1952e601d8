# Per-learner settings for `laylearn compare --learners-config` on the acquisition layer (and
# its benchmark, configs/bernoulli.yaml): every learner with a batch asks the paper's t = 8
# policies per iteration (Table II), so one iteration is one batch for the same robots whatever
# the learner. Nelder-Mead has no batch size (its steps ask 1 to n+1 policies). Settings not
# named keep the learner's defaults (docs/learners.md).
- {name: hill_climb, policies_per_iteration: 8}
- {name: genetic, policies_per_iteration: 8}
- {name: cmaes, policies_per_iteration: 8}
- {name: bayes_opt, policies_per_iteration: 8}
- {name: random_search, policies_per_iteration: 8}
