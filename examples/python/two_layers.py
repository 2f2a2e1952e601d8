"""A task, a layer and a learner of one's own, in Python (docs/tutorial.md): the C++ example
examples/custom-layer/ written again in Python. A throw at a target is a Python task; the bottom
layer learns a throw that lands 5 m away with the C++ policy gradient; the top layer, handed the
bottom's frozen throw, learns with a Python (1+1) evolution strategy the correction that carries
it to 8 m. Prints each layer's learned policy and score."""
import sys
import tempfile
from pathlib import Path

import numpy as np

import laylearn

GRAVITY = 9.81  # m/s^2


# The task: a pure function of (policy, trials, seed, settings), each trial from its own stream.
def throw_at_target(policy, trials, seed, settings):
    angle, speed = policy["angle"], policy["speed"]
    if settings["lower"] is not None:  # a lower layer's frozen throw, which this policy corrects
        below = laylearn.read_yaml(settings["lower"])["policy"]
        angle, speed = below["angle"] + angle, below["speed"] + speed
    out = []
    for k in range(trials):
        rng = np.random.default_rng(laylearn.Seed(seed).child(k).value)
        a = np.radians(angle + rng.normal(0, settings["angle_sd_deg"]))
        v = max(0.0, speed + rng.normal(0, settings["speed_sd"]))
        landed = v * v * np.sin(2 * a) / GRAVITY
        flight_s = 2 * v * np.sin(a) / GRAVITY
        out.append((-abs(landed - settings["target_m"]), flight_s, {"landed_m": float(landed)}))
    return out


laylearn.register_task(
    "throw_at_target", throw_at_target, score_unit="minus the miss distance (m)",
    settings={"target_m": 5.0, "angle_sd_deg": 1.0, "speed_sd": 0.1, "lower": None},
    inputs=[("lower", "the lower layer's throw, which this layer's policy corrects")])


# The learner: ask/tell with its whole state saved, so a run checkpoints and resumes exactly.
class OnePlusOne:
    """(1+1) evolution strategy with the 1/5 success rule: each iteration scores the parent and
    one child on fresh trials (the scores are noisy), keeps the better, and grows the step after
    a success, shrinks it after a failure."""

    def __init__(self, space, settings, seed):
        unknown = set(settings) - {"step"}
        if unknown:
            raise ValueError(f"unknown settings {sorted(unknown)}")
        self.space, self.step0 = space, float(settings.get("step", 2.0))
        if not self.step0 > 0:
            raise ValueError("step: a number > 0")
        self.step, self.rng = self.step0, np.random.default_rng(seed)
        self.parent = space.initial
        self.child = self.parent

    def ask(self):
        mutation = self.step * self.space.increments * self.rng.normal(size=len(self.space))
        self.child = self.space.clamp(self.parent + mutation)
        return [(self.parent, {"role": "parent"}), (self.child, {"role": "child"})]

    def tell(self, scores):
        success = scores[1] > scores[0]
        if success:
            self.parent = self.child
        self.step *= 1.5 if success else 1.5 ** -0.25

    def recommend(self):
        return self.parent

    def settings(self):
        return {"step": self.step0}

    def state(self):
        g = self.rng.bit_generator.state  # PCG64's 128-bit numbers written as text
        return {"step": self.step, "parent": self.parent.tolist(), "child": self.child.tolist(),
                "rng": [str(g["state"]["state"]), str(g["state"]["inc"]), g["has_uint32"],
                        g["uinteger"]]}

    def restore(self, state):
        s, inc, has, u = state["rng"]
        self.rng.bit_generator.state = {"bit_generator": "PCG64", "has_uint32": has,
                                        "uinteger": u, "state": {"state": int(s), "inc": int(inc)}}
        self.step = state["step"]
        self.parent, self.child = np.array(state["parent"]), np.array(state["child"])


laylearn.register_learner("one_plus_one_py", OnePlusOne)

# The layers: the experiment file of examples/custom-layer/throw.yaml, with the bottom layer
# learned by the C++ policy gradient and the top by the Python learner.
EXPERIMENT = """\
seed: 7
robots: 2
layers:
  - name: near
    task: {name: throw_at_target, target_m: 5}
    space:
      - {name: angle, unit: deg, initial: 30, increment: 2, lower: 10, upper: 80}
      - {name: speed, unit: m/s, initial: 5, increment: 0.25, lower: 1, upper: 15}
    learner: {name: policy_gradient, policies_per_iteration: 8, step_size: 1}
    trials_per_policy: 4
    budget: {iterations: 30}
    final_trials: 50
  - name: far
    uses: [near]                 # near's result.yaml goes into the task's `lower` setting
    task: {name: throw_at_target, target_m: 8}
    space:                       # a correction to near's throw
      - {name: angle, unit: deg, initial: 0, increment: 1, lower: -10, upper: 10}
      - {name: speed, unit: m/s, initial: 0, increment: 0.25, lower: -4, upper: 4}
    learner: {name: one_plus_one_py, step: 2}
    trials_per_policy: 4
    budget: {iterations: 60}
    final_trials: 50
"""

work = Path(sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp())
(work / "throw.yaml").write_text(EXPERIMENT)
stack = laylearn.run(work / "throw.yaml", work / "stack").stack
for name, run in stack.layers.items():
    result = run.result()
    values = ", ".join(f"{k} = {v:.3f}" for k, v in result["policy"].items())
    print(f"{name}: {values}; score {result['score']:.3f} ({result['score_unit']})")
print("report:", stack.path / "report.md")
