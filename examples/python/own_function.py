"""A laylearn learner on one's own function: CMA-ES and the Kohl-Stone policy gradient asked
and told from Python over a noisy 2-D function (docs/python.md)."""
import numpy as np

import laylearn

space = laylearn.ParameterSpace([
    {"name": "x", "initial": -3, "increment": 0.5, "lower": -5, "upper": 5},
    {"name": "y", "initial": 4, "increment": 0.5, "lower": -5, "upper": 5},
])
rng = np.random.default_rng(0)


def f(p):  # higher is better; the optimum is (1, -2)
    return -((p[0] - 1) ** 2 + 3 * (p[1] + 2) ** 2) + rng.normal(0, 0.1)


for name, settings in [("cmaes", {}), ("policy_gradient", {"policies_per_iteration": 10})]:
    learner = laylearn.make_learner(name, space, settings, seed=1)
    for _ in range(40):
        batch = learner.ask()                   # a list of numpy arrays
        learner.tell([f(p) for p in batch])     # one score per policy, in order
    print(f"{name}: {space.to_dict(learner.recommend())}")

# state() is plain JSON-compatible data: continue later, exactly.
saved = learner.state()
again = laylearn.make_learner("policy_gradient", space, {"policies_per_iteration": 10})
again.restore(saved)
assert all((a == b).all() for a, b in zip(learner.ask(), again.ask()))
