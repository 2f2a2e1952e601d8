"""Every learner by name through ask/tell; state and restore; determinism."""
import numpy as np
import pytest

import laylearn

SPACE = laylearn.ParameterSpace([
    {"name": "a", "initial": 0, "increment": 0.5, "lower": -5, "upper": 5},
    {"name": "b", "initial": 0, "increment": 0.5, "lower": -5, "upper": 5},
])
OPTIMUM = np.array([2.0, -1.0])


def score(p):
    return -float(np.sum((p - OPTIMUM) ** 2))


def iterate(learner, n):
    asked = []
    for _ in range(n):
        batch = learner.ask()
        assert batch and all(isinstance(p, np.ndarray) and p.shape == (2,) for p in batch)
        assert all(SPACE.contains(p) for p in batch)
        asked.append(np.array(batch))
        learner.tell([score(p) for p in batch])
    return asked


@pytest.mark.parametrize("name", laylearn.learner_names())
def test_every_learner_learns_and_resumes_exactly(name):
    learner = laylearn.make_learner(name, SPACE, seed=7)
    assert learner.name == name and isinstance(learner.settings, dict)

    iterate(learner, 4)
    state = learner.state()
    laylearn.dumps(state)  # JSON-compatible
    ahead = iterate(learner, 3)
    again = laylearn.make_learner(name, SPACE, seed=999)
    again.restore(state)
    for a, b in zip(ahead, iterate(again, 3)):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(learner.recommend(), again.recommend())
    same_seed = laylearn.make_learner(name, SPACE, seed=7)
    first = iterate(same_seed, 1)[0]
    fresh = laylearn.make_learner(name, SPACE, seed=7)
    np.testing.assert_array_equal(first, np.array(fresh.ask()))



def test_policy_gradient_learns_the_optimum():
    learner = laylearn.make_learner(
        "policy_gradient", SPACE, {"policies_per_iteration": 10, "step_size": 2}, seed=1)
    iterate(learner, 40)
    np.testing.assert_allclose(learner.recommend(), OPTIMUM, atol=0.6)
    assert learner.settings["policies_per_iteration"] == 10


def test_annotations_and_the_ask_tell_contract():
    learner = laylearn.make_learner("policy_gradient", SPACE, seed=3)
    assert learner.annotations == [] and not learner.waiting
    with pytest.raises(RuntimeError, match="before ask"):
        learner.tell([1.0])
    batch = learner.ask()
    assert learner.waiting
    signs = learner.annotations
    assert len(signs) == len(batch)
    for p, a in zip(batch, signs):
        for i, name in enumerate(SPACE.names):
            assert a["signs"][name] in (-1, 0, 1)
            assert p[i] == pytest.approx(a["signs"][name] * 0.5)  # base 0, eps 0.5
    with pytest.raises(ValueError, match="expected"):
        learner.tell([1.0])
    with pytest.raises(ValueError, match="not finite"):
        learner.tell([float("nan")] * len(batch))


def test_bad_settings_and_names():
    with pytest.raises(laylearn.InputError, match="learner.step_size"):
        laylearn.make_learner("policy_gradient", SPACE, {"step_size": "big"})
    with pytest.raises(laylearn.InputError, match="learner.nonsense"):
        laylearn.make_learner("policy_gradient", SPACE, {"nonsense": 1})
    with pytest.raises(laylearn.InputError, match="policy_gradient"):
        laylearn.make_learner("no_such_learner", SPACE)
    learner = laylearn.make_learner("cmaes", SPACE)
    with pytest.raises(ValueError):
        learner.restore({"not": "a state"})
