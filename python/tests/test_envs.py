"""laylearn.envs against what Gymnasium's check_env checks (Gymnasium is not in Debian 12, so
the checks are written here): the spaces, the reset/step contract and its return types, seeding
determinism, render and close."""
import importlib
import sys

import numpy as np
import pytest

import laylearn
from laylearn import envs
from laylearn import robot as R


def check_box(space, name):
    assert hasattr(space, "shape") and hasattr(space, "dtype"), f"{name} is not a Box"
    assert space.low.shape == space.shape and space.high.shape == space.shape
    assert np.all(space.low <= space.high)
    space.seed(3)
    a = [space.sample() for _ in range(5)]
    space.seed(3)
    assert all(np.array_equal(x, y) for x, y in zip(a, [space.sample() for _ in range(5)]))
    assert all(space.contains(x) for x in a)
    if np.all(np.isfinite(space.high)):
        assert not space.contains(space.high + 1)
    assert not space.contains(np.zeros(space.shape[0] + 1))


def check_contract(env):
    """The contract Gymnasium's env checker verifies: spaces, reset and step return values and
    their types, seeding determinism, render, close. Returns (reset obs, step result) per seed
    of (11, 11, 12), for the caller's own checks."""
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
    env.action_space.seed(0)
    action = env.action_space.sample()
    out = env.step(action)
    assert isinstance(out, tuple) and len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert isinstance(obs, np.ndarray) and obs.dtype == env.observation_space.dtype
    assert env.observation_space.contains(obs)
    assert isinstance(reward, float) and np.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict)
    # Seeding: the same seed gives the same reset and the same step.
    results = []
    for seed in (11, 11, 12):
        o0, _ = env.reset(seed=seed)
        results.append((o0, env.step(action)))
    assert np.array_equal(results[0][0], results[1][0])
    assert np.array_equal(results[0][1][0], results[1][1][0])
    assert results[0][1][1:4] == results[1][1][1:4]

    # reset(seed=None) after a seeded reset goes on from the generator, as Gymnasium's does.
    def second_episode():
        env.reset(seed=11)
        env.step(action)
        o, _ = env.reset()
        return o, env.step(action)[1]

    a, b = second_episode(), second_episode()
    assert np.array_equal(a[0], b[0]) and a[1] == b[1]
    text = env.render()
    assert env.render_mode != "ansi" or (isinstance(text, str) and text)
    env.close()
    env.close()  # twice is fine
    return results


def check_env(env):
    """check_contract, and what holds for the one-step layer environments."""
    results = check_contract(env)
    for _, step in results:
        assert step[2] is True and step[3] is False  # an episode is one evaluation
    assert np.array_equal(results[0][1][0], results[2][1][0])  # the action decides the policy
    return [(o0, step[0], step[1]) for o0, step in results]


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


def test_ers7_joints_passes_the_checks():
    env = envs.make("laylearn/Ers7Joints-v0", render_mode="ansi", max_frames=50)
    results = check_contract(env)
    assert not np.array_equal(results[0][0], results[2][0])  # another seed, another start
    assert env.observation_space.shape == (25,) and env.action_space.shape == (16,)
    np.testing.assert_array_equal(env.action_space.low, R.JOINT_LOWER_DEG)
    # Truncated after max_frames, with the frames counted in info.
    env.reset(seed=1)
    for k in range(50):
        _, _, terminated, truncated, info = env.step(R.default_stance())
        assert not terminated and truncated == (k == 49)
    assert info["frames"] == 50 and info["time_s"] == pytest.approx(0.4)
    with pytest.raises(ValueError, match="16 joint targets"):
        env.step(np.zeros(12))


def test_ers7_joints_rewards_walking_and_a_captured_ball():
    env = envs.Ers7JointsEnv(frame_skip=5, max_frames=500)
    obs, _ = env.reset(seed=3)
    start = env.robot.torso_pose
    walk = R.Walk()
    walk.command(forward=1)
    total, speeds = 0.0, []
    for _ in range(50):  # 2 s: the agent sends the walk engine's targets, 5 frames a step
        targets = walk.next_targets(R.default_stance())
        obs, reward, terminated, truncated, info = env.step(targets)
        for _ in range(4):
            walk.next_targets(R.default_stance())
        total += reward
        speeds.append(obs[19])
        assert not terminated
    moved = np.hypot(env.robot.torso_pose["x_mm"] - start["x_mm"],
                     env.robot.torso_pose["y_mm"] - start["y_mm"]) / 1000
    assert total > 0.15 and total == pytest.approx(moved, rel=0.35)
    assert np.mean(speeds) > 50  # the observed forward speed (mm/s)
    # The chin brought down over a ball against the chest: captured, +1, the episode ends.
    tilt = R.JOINTS.index("neck_tilt")
    down = R.default_stance()
    down[tilt] = -75
    for ball_x, expected in ((130, True), (400, False)):
        env.reset(seed=3)
        env.robot.reset(x_mm=0, y_mm=0, heading_deg=0, ball=(ball_x, 0))
        for _ in range(12):
            _, reward, terminated, _, info = env.step(down)
            if terminated:
                break
        assert info["captured"] == expected and terminated == expected
        assert (reward > 0.9) == expected  # 1, and the few mm the torso moved


def test_the_package_imports_without_gymnasium(monkeypatch):
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # import gymnasium now fails
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", None)
    fresh = importlib.reload(envs)
    try:
        assert fresh._gym is None and fresh.Box is fresh._OwnBox and fresh.Env is fresh._OwnEnv
    finally:
        monkeypatch.undo()
        importlib.reload(envs)
