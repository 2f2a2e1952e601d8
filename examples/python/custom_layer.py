"""A custom Python layer learned with the policy gradient (docs/python.md): a throw at a target
8 m away, a Python function registered as a task, learned by `laylearn.learn` with the C++
bookkeeping (logs, checkpoints, resume, report) on two robots."""
import sys
import tempfile
from pathlib import Path

import numpy as np

import laylearn


def throw(policy, trials, seed):
    """One trial per throw: the value is minus the miss in metres (higher is better)."""
    out = []
    for k in range(trials):
        rng = np.random.default_rng(laylearn.Seed(seed).child(k).value)  # trial k's own stream
        speed = policy["speed"] + rng.normal(0, 0.1)  # release noise
        distance = speed ** 2 * np.sin(2 * np.radians(policy["angle"])) / 9.81
        out.append((-abs(distance - 8.0), 2.0, {"distance": float(distance)}))
    return out


laylearn.register_task("throw", throw, score_unit="minus metres")

CONFIG = """\
layer: throw
seed: 1
robots: 2
task: {name: throw}
space:
  - {name: speed, unit: m/s, initial: 6, increment: 0.3, lower: 3, upper: 15}
  - {name: angle, unit: deg, initial: 20, increment: 2, lower: 5, upper: 80}
learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 1}
trials_per_policy: 4
budget: {iterations: 25}
final_trials: 40
"""

work = Path(sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp())
(work / "throw.yaml").write_text(CONFIG)
result = laylearn.learn(work / "throw.yaml", work / "run", progress=print)
print(f"learned {result.policy}: score {result.score:.3f} {result.score_unit}")
print("iterations logged:", len(result.run.iterations()), "in", result.run.path)
print("report:", laylearn.report(result.run.path)["markdown"])
