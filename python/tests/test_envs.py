"""laylearn.envs against what Gymnasium's check_env checks (Gymnasium is not in Debian 12, so
the checks are written here): the spaces, the reset/step contract and its return types, seeding
determinism, render and close."""
import importlib
import sys

import numpy as np
import pytest

import laylearn
from laylearn import envs


def check_box(space, name):
    assert hasattr(space, "shape") and hasattr(space, "dtype"), f"{name} is not a Box"
    assert space.low.shape == space.shape and space.high.shape == space.shape
    assert np.all(space.low <= space.high)
    space.seed(3)
    a = [space.sample() for _ in range(5)]
    space.seed(3)
    assert all(np.array_equal(x, y) for x, y in zip(a, [space.sample() for _ in range(5)]))
    assert all(space.contains(x) for x in a)
    assert not space.contains(space.high + 1)
    assert not space.contains(np.zeros(space.shape[0] + 1))


def check_env(env):
    """The contract Gymnasium's env checker verifies, for these one-step environments."""
    check_box(env.action_space, "action_space")
    check_box(env.observation_space, "observation_space")
    assert env.render_mode is None or env.render_mode in env.metadata["render_modes"]
    # reset: (obs, info), obs in the observation space with its dtype, info a dict.
    out = env.reset(seed=5)
    assert isinstance(out, tuple) and len(out) == 2
    obs, info = out
    assert isinstance(obs, np.ndarray) and obs.dtype == env.observation_space.dtype
    assert env.observation_space.contains(obs) and isinstance(info, dict)
    # step: (obs, reward, terminated, truncated, info) with their types.
    action = env.action_space.sample()
    out = env.step(action)
    assert isinstance(out, tuple) and len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert env.observation_space.contains(obs) and obs.dtype == env.observation_space.dtype
    assert isinstance(reward, float) and np.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict)
    assert terminated  # an episode is one evaluation
    # Seeding: the same seed gives the same reset and the same step; another seed another step.
    results = []
    for seed in (11, 11, 12):
        o0, _ = env.reset(seed=seed)
        o1, r, *_ = env.step(action)
        results.append((o0, o1, r))
    assert np.array_equal(results[0][0], results[1][0])
    assert np.array_equal(results[0][1], results[1][1]) and results[0][2] == results[1][2]
    assert np.array_equal(results[0][1], results[2][1])  # the action decides the policy
    # reset(seed=None) after a seeded reset goes on from the generator, as Gymnasium's does.
    def second_episode_reward():
        env.reset(seed=11)
        env.step(action)
        env.reset()
        return env.step(action)[1]

    assert second_episode_reward() == second_episode_reward()
    text = env.render()
    assert env.render_mode != "ansi" or (isinstance(text, str) and text)
    env.close()
    env.close()  # twice is fine
    return results


def quadratic_env(source, **kw):
    return envs.LayerEnv(source / "configs" / "quadratic.yaml", **kw)


def test_a_layer_env_passes_the_checks(source):
    env = quadratic_env(source, render_mode="ansi")
    results = check_env(env)
    assert results[0][2] != results[2][2]  # other trial seeds, other noise
    assert "noisy_quadratic" in env.render()


def test_the_reward_is_the_learning_runs_score(source):
    env = quadratic_env(source)
    env.reset(seed=1)
    _, reward, _, _, info = env.step(np.array([3.0, -2.0, 5.0]))
    again = env.task.evaluate([3.0, -2.0, 5.0], env.trials, info["seed"])
    assert reward == env.task.score(again) and len(info["trials"]) == env.trials == 3
    _, _, _, _, info = env.step(np.array([30.0, -2.0, 5.0]))
    assert info["clipped"] and info["policy"]["x"] == 10.0


def test_bad_use_is_refused(source):
    env = quadratic_env(source)
    with pytest.raises(RuntimeError, match="before reset"):
        env.step(np.zeros(3))
    env.reset()
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(2))
    with pytest.raises(ValueError, match="render_mode"):
        quadratic_env(source, render_mode="human")


def test_the_ers7_gait_env(source):
    env = envs.make("laylearn/Ers7Gait-v0", trials=1)
    assert env.action_space.shape == (12,)
    obs, info = env.reset(seed=2)
    assert info["names"][0] == "front_locus_height"
    _, reward, terminated, _, info = env.step(obs)
    assert terminated and info["score_unit"] == "mm/s" and reward > 50  # the hand-tuned gait walks
    assert info["robot_seconds"] > 1


def test_the_ers7_acquisition_env_is_built(source):
    env = envs.make("laylearn/Ers7Acquisition-v0")
    assert env.trials == 12 and env.task.score_unit and env.action_space.shape == (len(env.space),)
    with pytest.raises(ValueError, match="no environment"):
        envs.make("laylearn/Nothing-v0")


def test_the_package_imports_without_gymnasium(monkeypatch):
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # import gymnasium now fails
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", None)
    fresh = importlib.reload(envs)
    try:
        assert fresh._gym is None and fresh.Box is fresh._OwnBox and fresh.Env is fresh._OwnEnv
    finally:
        monkeypatch.undo()
        importlib.reload(envs)
