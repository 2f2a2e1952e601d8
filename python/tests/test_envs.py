"""laylearn.envs against what Gymnasium's check_env checks (Gymnasium is not in Debian 12, so
the checks are written here): the spaces, the reset/step contract and its return types, seeding
determinism, render and close."""
import importlib
import sys
import types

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
    with pytest.raises(RuntimeError, match="reset"):  # the episode is over
        env.step(R.default_stance())
    env.reset(seed=1)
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


def test_ers7_joints_renders_rgb_arrays():
    env = envs.Ers7JointsEnv(render_mode="rgb_array", frame_skip=4, width=160, height=120)
    assert env.render() is None  # before reset
    env.reset(seed=2)
    first = env.render()
    assert first.shape == (120, 160, 3) and first.dtype == np.uint8
    assert env.metadata["render_fps"] == pytest.approx(31.25)
    assert envs.Ers7JointsEnv.metadata["render_fps"] == 125  # the class's stays
    for _ in range(10):
        env.step(R.default_stance())
    assert env.render().shape == first.shape
    head = envs.Ers7JointsEnv(render_mode="rgb_array", camera="head", width=208, height=160)
    head.reset(seed=2)
    assert head.render().shape == (160, 208, 3)
    with pytest.raises(ValueError, match="camera"):
        envs.Ers7JointsEnv(render_mode="rgb_array", camera="top")
    with pytest.raises(ValueError, match="width and height"):
        envs.Ers7JointsEnv(render_mode="rgb_array", width=2000)
    with pytest.raises(ValueError, match="render_mode"):
        envs.Ers7JointsEnv(render_mode="human")


def wave(step, n):
    """Joint targets that move every joint a little, different per robot and step."""
    base = R.default_stance()
    return np.stack([base + 8 * np.sin(0.3 * step + i + np.arange(16)) for i in range(n)])


def test_the_vector_env_steps_each_robot_as_the_env_does():
    n, steps = 3, 30
    vec = envs.Ers7JointsVectorEnv(num_envs=n, frame_skip=2, max_frames=400, threads=2)
    assert vec.observation_space.shape == (n, 25) and vec.action_space.shape == (n, 16)
    assert vec.single_action_space.shape == (16,) and vec.single_observation_space.shape == (25,)
    np.testing.assert_array_equal(vec.action_space.low[1], R.JOINT_LOWER_DEG)
    obs, info = vec.reset(seed=10)
    assert obs.shape == (n, 25) and obs.dtype == np.float64 and len(info["ball"]) == n
    got = [obs]
    for k in range(steps):
        o, rewards, terminated, truncated, infos = vec.step(wave(k, n))
        assert rewards.shape == (n,) and rewards.dtype == np.float64
        assert terminated.dtype == bool and truncated.dtype == bool
        assert infos["frames"].shape == (n,) and infos["_frames"].all()
        got.append((o, rewards, terminated, truncated))
    # Robot i is Ers7JointsEnv after reset(seed=10 + i), bit for bit, and so with 1 thread.
    for i in range(n):
        env = envs.Ers7JointsEnv(frame_skip=2, max_frames=400)
        o, _ = env.reset(seed=10 + i)
        np.testing.assert_array_equal(o, got[0][i])
        for k in range(steps):
            o, r, term, trunc, _ = env.step(wave(k, n)[i])
            vo, vr, vterm, vtrunc = got[k + 1]
            np.testing.assert_array_equal(o, vo[i])
            assert (r, term, trunc) == (vr[i], vterm[i], vtrunc[i])
    one = envs.Ers7JointsVectorEnv(num_envs=n, frame_skip=2, max_frames=400, threads=1)
    np.testing.assert_array_equal(one.reset(seed=10)[0], got[0])
    for k in range(steps):
        np.testing.assert_array_equal(one.step(wave(k, n))[0], got[k + 1][0])
    with pytest.raises(ValueError, match=r"shape \(3, 16\)"):
        vec.step(np.zeros((2, 16)))
    with pytest.raises(RuntimeError, match="before reset"):
        envs.Ers7JointsVectorEnv(num_envs=2).step(np.zeros((2, 16)))
    with pytest.raises(ValueError, match="2 seeds"):
        envs.Ers7JointsVectorEnv(num_envs=2).reset(seed=[1, 2, 3])


def test_the_vector_env_resets_an_ended_robot_at_its_next_step():
    vec = envs.Ers7JointsVectorEnv(num_envs=2, max_frames=4, render_mode="rgb_array",
                                   width=64, height=48)
    assert vec.metadata["autoreset_mode"] == "NextStep"
    vec.reset(seed=[5, 6])
    for k in range(4):
        _, _, terminated, truncated, _ = vec.step(wave(k, 2))
    assert list(truncated) == [True, True] and not terminated.any()
    obs, rewards, terminated, truncated, infos = vec.step(wave(4, 2))
    assert not rewards.any() and not terminated.any() and not truncated.any()
    assert list(infos["frames"]) == [0, 0]
    # The new episode's start is the single env's next unseeded reset.
    env = envs.Ers7JointsEnv(max_frames=4)
    env.reset(seed=5)
    np.testing.assert_array_equal(env.reset()[0], obs[0])
    pictures = vec.render()
    assert len(pictures) == 2 and pictures[0].shape == (48, 64, 3)
    vec.close()


def fake_gymnasium():
    """A stand-in for the gymnasium package (not in Debian 12) with the parts envs.py uses."""
    gym = types.ModuleType("gymnasium")
    spaces = types.ModuleType("gymnasium.spaces")

    class Env:
        metadata = {"render_modes": []}
        render_mode = None
        _np_random = None

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random = np.random.default_rng()
            return self._np_random

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._np_random = np.random.default_rng(seed)

    class Box:
        def __init__(self, low, high, shape=None, dtype=np.float32):
            self.dtype = np.dtype(dtype)
            self.shape = tuple(shape) if shape is not None else np.shape(low)
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape)
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape)

    gym.registry = {}

    def register(id, entry_point, **kwargs):
        assert id not in gym.registry, f"{id} registered twice"
        gym.registry[id] = dict(entry_point=entry_point, **kwargs)

    vector = types.ModuleType("gymnasium.vector")

    class VectorEnv:
        metadata = {}

    vector.VectorEnv = VectorEnv
    gym.Env, gym.register, gym.spaces, spaces.Box, gym.vector = Env, register, spaces, Box, vector
    return gym, spaces


def test_with_gymnasium_the_environments_are_registered_gymnasium_envs(monkeypatch):
    gym, spaces = fake_gymnasium()
    monkeypatch.setitem(sys.modules, "gymnasium", gym)
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", spaces)
    fresh = importlib.reload(envs)
    try:
        assert fresh.Env is gym.Env and fresh.Box is spaces.Box
        assert set(gym.registry) == set(fresh.ENVIRONMENTS) == {
            "laylearn/Ers7Gait-v0", "laylearn/Ers7Acquisition-v0", "laylearn/Ers7Joints-v0"}
        for id, entry in gym.registry.items():
            module, name = entry["entry_point"].split(":")
            cls = getattr(importlib.import_module(module), name)
            assert cls is fresh.ENVIRONMENTS[id] and issubclass(cls, gym.Env)
        # A one-step episode for the layers, none for the joints.
        assert gym.registry["laylearn/Ers7Gait-v0"]["max_episode_steps"] == 1
        assert gym.registry["laylearn/Ers7Joints-v0"]["max_episode_steps"] is None
        # What gymnasium.make would build works on gymnasium's own Env and Box.
        env = fresh.Ers7JointsEnv(max_frames=5)
        assert isinstance(env, gym.Env) and isinstance(env.action_space, spaces.Box)
        obs, _ = env.reset(seed=4)
        again, _ = fresh.Ers7JointsEnv(max_frames=5).reset(seed=4)
        np.testing.assert_array_equal(obs, again)
        assert env.step(R.default_stance())[0].shape == (25,)
        vec = fresh.Ers7JointsVectorEnv(num_envs=2, max_frames=5)
        assert isinstance(vec, gym.vector.VectorEnv) and vec.reset(seed=1)[0].shape == (2, 25)
    finally:
        monkeypatch.undo()
        importlib.reload(envs)


def test_the_package_imports_without_gymnasium(monkeypatch):
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # import gymnasium now fails
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", None)
    fresh = importlib.reload(envs)
    try:
        assert fresh._gym is None and fresh.Box is fresh._OwnBox and fresh.Env is fresh._OwnEnv
    finally:
        monkeypatch.undo()
        importlib.reload(envs)
