"""A Python learner registered beside the C++ ones: learned through the C++ bookkeeping (logs,
checkpoints, resume), its settings and errors reported as the program's."""
import numpy as np
import pytest

import laylearn


class OnePlusOne:
    """A (1+1) evolution strategy with the 1/5 success rule, deterministic from its seed."""

    def __init__(self, space, settings, seed):
        unknown = set(settings) - {"sigma"}
        if unknown:
            raise ValueError(f"unknown settings {sorted(unknown)}")
        self.space = space
        self.sigma = float(settings.get("sigma", 0.3))
        self.rng = np.random.default_rng(seed)
        self.best = space.initial
        self.best_score = None
        self.trial = None

    def ask(self):
        if self.best_score is None:
            return [self.best]
        step = self.rng.normal(0, self.sigma, len(self.space)) * (self.space.upper - self.space.lower) / 10
        self.trial = self.space.clamp(self.best + step)
        return [(self.trial, {"sigma": self.sigma})]

    def tell(self, scores):
        if self.best_score is None:
            self.best_score = scores[0]
            return
        if scores[0] > self.best_score:
            self.best, self.best_score = self.trial, scores[0]
            self.sigma *= 1.5
        else:
            self.sigma *= 1.5 ** -0.25

    def recommend(self):
        return self.best

    def settings(self):
        return {"sigma": self.sigma}

    def state(self):
        g = self.rng.bit_generator.state  # PCG64's 128-bit numbers are written as text
        return {"best": self.best.tolist(), "best_score": self.best_score, "sigma": self.sigma,
                "rng": [str(g["state"]["state"]), str(g["state"]["inc"]), g["has_uint32"],
                        g["uinteger"]]}

    def restore(self, state):
        self.best = np.array(state["best"])
        self.best_score, self.sigma = state["best_score"], state["sigma"]
        s, inc, has, u = state["rng"]
        self.rng.bit_generator.state = {"bit_generator": "PCG64", "has_uint32": has,
                                        "uinteger": u,
                                        "state": {"state": int(s), "inc": int(inc)}}


laylearn.register_learner("py_one_plus_one", OnePlusOne)

CONFIG = """\
layer: es
seed: 2
robots: 2
task: {{name: noisy_quadratic, optimum: {{x: 3, y: -2}}, noise_sd: 0.5}}
space:
  - {{name: x, initial: 0, increment: 0.5, lower: -10, upper: 10}}
  - {{name: y, initial: 0, increment: 0.5, lower: -10, upper: 10}}
learner: {learner}
trials_per_policy: 2
budget: {{iterations: 60}}
final_trials: 10
"""


def config(tmp_path, learner="{name: py_one_plus_one}"):
    f = tmp_path / "es.yaml"
    f.write_text(CONFIG.format(learner=learner))
    return f


def test_a_python_learner_learns_and_resumes_to_the_same_bytes(tmp_path):
    assert "py_one_plus_one" in laylearn.learner_names()
    whole = laylearn.learn(config(tmp_path), tmp_path / "whole")
    assert whole.policy["x"] == pytest.approx(3, abs=0.7)
    assert whole.policy["y"] == pytest.approx(-2, abs=0.7)
    records = whole.run.iterations()
    assert records[0]["learner"] == "py_one_plus_one" and "sigma" in records[5]
    assert "sigma" in records[5]["policies"][0]  # the annotations are logged

    def stop(progress):
        if progress["iteration"] == 20:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        laylearn.learn(config(tmp_path), tmp_path / "cut", on_iteration=stop)
    laylearn.learn(config(tmp_path), tmp_path / "cut", resume=True)
    for f in ("iterations.jsonl", "result.yaml"):
        assert (tmp_path / "cut" / f).read_bytes() == (tmp_path / "whole" / f).read_bytes()


def test_a_python_learner_from_make_learner():
    space = laylearn.ParameterSpace([{"name": "a", "initial": 0, "increment": 1, "lower": -5,
                                      "upper": 5}])
    learner = laylearn.make_learner("py_one_plus_one", space, {"sigma": 0.5}, seed=4)
    assert learner.settings == {"sigma": 0.5}
    learner.ask()
    learner.tell([1.0])
    batch = learner.ask()
    assert learner.annotations == [{"sigma": 0.5}] and batch[0].shape == (1,)


def test_bad_settings_and_a_broken_learner(tmp_path):
    with pytest.raises(laylearn.InputError, match=r"learner.*py_one_plus_one.*unknown settings"):
        laylearn.learn(config(tmp_path, "{name: py_one_plus_one, speed: 1}"), tmp_path / "bad")
    assert not (tmp_path / "bad").exists()

    class OutOfBounds(OnePlusOne):
        def ask(self):
            return [self.space.upper + 1]

    laylearn.register_learner("py_out_of_bounds", OutOfBounds)
    with pytest.raises(RuntimeError, match=r"py_out_of_bounds.*ask\(\).*outside"):
        laylearn.learn(config(tmp_path, "{name: py_out_of_bounds}"), tmp_path / "oob")
    with pytest.raises(ValueError, match="exists"):
        laylearn.register_learner("policy_gradient", OnePlusOne)
