"""Gymnasium-style environments over laylearn's layers (docs/python.md, "Environments").

An episode is one evaluation of a policy of one layer: the action is the layer's parameters
(a ``Box`` with the space's bounds), the reward the task's score of ``trials_per_policy`` trials
(the score a learning run would give that policy), and the episode ends there (``terminated``).
So each layer is a bandit problem for any black-box or RL library.

    Ers7Gait-v0          configs/gait.yaml: the 12 gait parameters, reward the mean speed (mm/s)
                         of 3 traversals of the field
    Ers7Acquisition-v0   configs/acquisition.yaml: the acquisition parameters, reward the
                         capture rate of 12 trials walked on configs/gait-learned.yaml
    LayerEnv(config)     the same for any learn config (a C++ or a Python task)
    Ers7Joints-v0        the robot itself, joint by joint at the 8 ms servo frame
    Ers7JointsVectorEnv  n such robots stepped together on C++ threads (Gymnasium's vector API)

The API follows Gymnasium's (``reset(seed=None, options=None) -> (obs, info)``,
``step(action) -> (obs, reward, terminated, truncated, info)``, ``action_space``,
``observation_space``, ``render_mode``, ``close()``). Gymnasium is not needed: without it the
environments are built on this module's own ``Env`` and ``Box``; with it they are
``gymnasium.Env`` subclasses with ``gymnasium.spaces.Box`` spaces, registered under the ids
above (``gymnasium.make("laylearn/Ers7Gait-v0")``).
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Optional

import numpy as np

from . import _laylearn

try:  # Gymnasium is not packaged for Debian 12: everything below works without it.
    import gymnasium as _gym
    from gymnasium.spaces import Box as _GymBox
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _GymBox = None


class _OwnBox:
    """A box in R^n, as gymnasium.spaces.Box (the part of it these environments use)."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        shape = tuple(shape) if shape is not None else np.shape(low)
        self.shape = shape
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: low > high")
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed: Optional[int] = None) -> list:
        ss = np.random.SeedSequence(seed)
        self._np_random = np.random.Generator(np.random.PCG64(ss))
        return [ss.entropy]

    def sample(self, mask=None) -> np.ndarray:
        if mask is not None:
            raise ValueError("Box.sample takes no mask")
        # As Gymnasium's Box: uniform where bounded, normal where unbounded both ways, shifted
        # exponential where bounded on one side.
        g = self.np_random
        lo_ok, hi_ok = np.isfinite(self.low), np.isfinite(self.high)
        out = np.empty(self.shape)
        both, neither = lo_ok & hi_ok, ~lo_ok & ~hi_ok
        out[both] = g.uniform(self.low[both], self.high[both])
        out[neither] = g.normal(size=int(neither.sum()))
        low_only, high_only = lo_ok & ~hi_ok, ~lo_ok & hi_ok
        out[low_only] = self.low[low_only] + g.exponential(size=int(low_only.sum()))
        out[high_only] = self.high[high_only] - g.exponential(size=int(high_only.sum()))
        return out.astype(self.dtype)

    def contains(self, x) -> bool:
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def __contains__(self, x) -> bool:
        return self.contains(x)

    def __repr__(self) -> str:
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"

    def __eq__(self, other) -> bool:
        return (isinstance(other, _OwnBox) and self.shape == other.shape
                and self.dtype == other.dtype and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))


class _OwnEnv:
    """The part of gymnasium.Env these environments rely on."""

    metadata: dict = {"render_modes": []}
    render_mode: Optional[str] = None
    spec = None
    _np_random: Optional[np.random.Generator] = None

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self._np_random = np.random.Generator(np.random.PCG64(np.random.SeedSequence()))
        return self._np_random

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        if seed is not None:
            self._np_random = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))

    @property
    def unwrapped(self):
        return self

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False


Box = _GymBox if _GymBox is not None else _OwnBox
Env = _gym.Env if _gym is not None else _OwnEnv


class LayerEnv(Env):
    """One layer of a learn config as a one-step episode (module docstring).

    ``obs`` is the policy the episode evaluated (at ``reset``, the space's initial policy);
    an action outside the bounds is clipped to them (``info["clipped"]``). Episode k after
    ``reset(seed=s)`` evaluates with a trial seed drawn from the environment's generator, so a
    seeded reset fixes the step's trials. ``render_mode="ansi"``: ``render()`` returns the last
    evaluation as text.
    """

    metadata = {"render_modes": ["ansi"]}

    def __init__(self, config: os.PathLike | str, render_mode: Optional[str] = None,
                 trials: Optional[int] = None):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: one of {self.metadata['render_modes']} or None, "
                             f"not {render_mode!r}")
        self.render_mode = render_mode
        self.config_file = Path(config)
        c = _laylearn.read_yaml(self.config_file)
        dir = self.config_file.parent
        if "space" in c:
            self.space = _laylearn.ParameterSpace(c["space"])
        elif "space_file" in c:
            self.space = _laylearn.ParameterSpace.from_file(dir / c["space_file"])
        else:
            raise _laylearn.InputError(f"{self.config_file}: a key 'space' or 'space_file'")
        self.task = _laylearn.make_task(c["task"], self.space, dir)
        self.trials = int(trials if trials is not None else c.get("trials_per_policy", 1))
        if self.trials < 1:
            raise ValueError(f"trials: a whole number >= 1, not {self.trials}")
        low, high = self.space.lower, self.space.upper
        self.action_space = Box(low=low, high=high, dtype=np.float64)
        self.observation_space = Box(low=low, high=high, dtype=np.float64)
        self._policy = None
        self._last = None

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        if options:
            raise ValueError(f"reset takes no options, not {options!r}")
        self._policy = self.space.initial.astype(np.float64)
        self._last = None
        return self._policy.copy(), {"names": self.space.names}

    def step(self, action):
        if self._policy is None:
            raise RuntimeError("step() before reset()")
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != self.action_space.shape:
            raise ValueError(f"an action of shape {self.action_space.shape}, not {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("an action with a non-finite value")
        policy = np.clip(a, self.space.lower, self.space.upper)
        seed = int(self.np_random.integers(0, 2**63))
        trials = self.task.evaluate(policy, self.trials, seed)
        reward = float(self.task.score(trials))
        info = {"trials": [t.to_dict() for t in trials], "score_unit": self.task.score_unit,
                "robot_seconds": float(sum(t.robot_seconds for t in trials)), "seed": seed,
                "clipped": bool(np.any(policy != a)), "policy": self.space.to_dict(policy)}
        self._policy = policy
        self._last = (policy, reward, info)
        return policy.copy(), reward, True, False, info

    def render(self):
        if self.render_mode != "ansi":
            return None
        if self._last is None:
            return "no evaluation yet\n"
        policy, reward, info = self._last
        values = ", ".join(f"{k}={v:.4g}" for k, v in info["policy"].items())
        return f"{self.task.name}: {values} -> {reward:.4g} {info['score_unit']}\n"


def _shipped(name: str) -> Path:
    """A shipped config, from the data folder the library finds (laylearn.data_dir())."""
    f = Path(_laylearn.data_dir()) / "configs" / name
    if not f.is_file():
        raise FileNotFoundError(f"{f}: the shipped config {name} is not there; set "
                                f"LAYLEARN_DATA_DIR to the folder holding configs/ and models/")
    return f


class Ers7GaitEnv(LayerEnv):
    """Ers7Gait-v0: the gait layer (configs/gait.yaml) as a one-step episode."""

    def __init__(self, render_mode: Optional[str] = None, trials: Optional[int] = None):
        super().__init__(_shipped("gait.yaml"), render_mode=render_mode, trials=trials)


class Ers7AcquisitionEnv(LayerEnv):
    """Ers7Acquisition-v0: the acquisition layer (configs/acquisition.yaml, walking on
    configs/gait-learned.yaml) as a one-step episode."""

    def __init__(self, render_mode: Optional[str] = None, trials: Optional[int] = None):
        super().__init__(_shipped("acquisition.yaml"), render_mode=render_mode, trials=trials)


ENVIRONMENTS = {
    "laylearn/Ers7Gait-v0": Ers7GaitEnv,
    "laylearn/Ers7Acquisition-v0": Ers7AcquisitionEnv,
}


def make(id: str, **kwargs: Any):
    """The environment `id` (one of ENVIRONMENTS), without Gymnasium."""
    if id not in ENVIRONMENTS:
        raise ValueError(f"no environment {id!r}: one of {', '.join(ENVIRONMENTS)}")
    return ENVIRONMENTS[id](**kwargs)


if _gym is not None:  # pragma: no cover - depends on the machine
    for _id, _cls in ENVIRONMENTS.items():
        if _id not in _gym.registry:
            _gym.register(id=_id, entry_point=f"{__name__}:{_cls.__name__}",
                          max_episode_steps=1)


class Ers7JointsEnv(Env):
    """Ers7Joints-v0: the ERS-7 on the field, driven joint by joint.

    action       the 16 joint targets in degrees (laylearn.robot.JOINTS order), a Box with the
                 joints' limits; targets outside them are clamped by the servos, as Sony's are
    step         ``frame_skip`` 8 ms servo frames (default 1) holding the action
    observation  25 float64: the 16 joint angles (deg); the torso's roll, pitch, heading (deg);
                 its forward and leftward speed (mm/s) and yaw rate (deg/s); the camera's ball
                 percept: seen (1/0), angle (deg, + left) and distance (mm), zeros when not seen
    reward       the metres walked along the torso's heading in the step (forward speed times the
                 step's time), plus 1 when the ball is captured
    captured     the ball held under the chin as the capture sensor reads it
                 (robot/capture_motion.hpp): the neck-tilt target at or below -73 deg while the
                 joint stalls above -73 deg, the ball's centre 40 to 160 mm in front of the torso
                 origin and within 60 mm of its midline; the episode then terminates
    terminated   captured, or the robot fell (no reward for that step beyond what it walked)
    truncated    after ``max_frames`` frames (default 1250: 10 s)
    reset        the robot at a random place and heading of the field's own half (x from -1500
                 to -500 mm, y from -500 to 500, heading -30 to 30 deg) in the default stance,
                 the ball 300 to 700 mm ahead within 20 deg of its heading, both drawn from the
                 environment's generator (a seeded reset fixes the episode); the camera's noise
                 is seeded from it too
    render       ``render_mode="rgb_array"``: ``render()`` returns the scene as it is now, a
                 (height, width, 3) uint8 array drawn by MuJoCo off screen (Robot.render):
                 ``camera="follow"`` (default) from behind and above the robot, ``"head"`` the
                 robot's own camera; ``render_fps`` is the step rate, 125 / frame_skip.
                 ``render_mode="ansi"``: a line of text (time, torso, ball).
    """

    metadata = {"render_modes": ["ansi", "rgb_array"], "render_fps": 125}

    def __init__(self, render_mode: Optional[str] = None, frame_skip: int = 1,
                 max_frames: int = 1250, width: int = 480, height: int = 360,
                 camera: str = "follow"):
        from . import robot as _robot
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: one of {self.metadata['render_modes']} or None, "
                             f"not {render_mode!r}")
        if frame_skip < 1 or max_frames < 1:
            raise ValueError("frame_skip and max_frames: whole numbers >= 1")
        if camera not in ("follow", "head"):
            raise ValueError(f"camera: 'follow' or 'head', not {camera!r}")
        if not (1 <= int(width) <= 1280 and 1 <= int(height) <= 960):
            raise ValueError(f"width and height: 1..1280 and 1..960 pixels, not {width} x {height}")
        self.render_mode = render_mode
        self.frame_skip = int(frame_skip)
        self.max_frames = int(max_frames)
        self.metadata = {**type(self).metadata, "render_fps": 125 / self.frame_skip}
        self._render_size = (int(width), int(height))
        self._render_camera = camera
        self._R = _robot
        self.robot = _robot.Robot("field")
        self.action_space = Box(low=_robot.JOINT_LOWER_DEG, high=_robot.JOINT_UPPER_DEG,
                                dtype=np.float64)
        self.observation_space = Box(low=-np.inf, high=np.inf, shape=(25,), dtype=np.float64)
        self._camera = None
        self._over = False

    def _observation(self):
        return self._R.joints_observation(self._camera)

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        if options:
            raise ValueError(f"reset takes no options, not {options!r}")
        g = self.np_random
        x, y = g.uniform(-1500, -500), g.uniform(-500, 500)
        heading = g.uniform(-30, 30)
        d, a = g.uniform(300, 700), np.radians(heading + g.uniform(-20, 20))
        self.robot.reset(x_mm=x, y_mm=y, heading_deg=heading,
                         ball=(x + d * np.cos(a), y + d * np.sin(a)))
        self._camera = self.robot.camera(seed=int(g.integers(0, 2**63)))
        self._camera.observe()
        self._frames = 0
        self._over = False
        return self._observation(), {"ball": self.robot.ball, "torso": self.robot.torso_pose}

    def step(self, action):
        if self._camera is None:
            raise RuntimeError("step() before reset()")
        if self._over:
            raise RuntimeError("step() after the episode ended (terminated or truncated): "
                               "reset() first")
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (16,):
            raise ValueError(f"an action of 16 joint targets, not shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("an action with a non-finite value")
        r = self._R.joints_step(self._camera, a, self.frame_skip, self.max_frames - self._frames)
        self._frames += r["frames"]
        walked, captured, fallen = r["walked_m"], r["captured"], r["fallen"]
        reward = float(walked + (1.0 if captured else 0.0))
        terminated = bool(captured or fallen)
        truncated = bool(not terminated and self._frames >= self.max_frames)
        self._over = terminated or truncated
        info = {"captured": captured, "fallen": fallen, "time_s": self.robot.time_s,
                "frames": self._frames}
        return self._observation(), reward, terminated, truncated, info

    def render(self):
        if self.render_mode is None or self._camera is None:
            return None
        if self.render_mode == "rgb_array":
            w, h = self._render_size
            return self.robot.render(width=w, height=h, camera=self._render_camera)
        p = self.robot.torso_pose
        return (f"t={self.robot.time_s:.3f} s torso=({p['x_mm']:.0f}, {p['y_mm']:.0f}) mm "
                f"heading={p['heading_deg']:.1f} deg ball={self.robot.ball_in_body_mm[:2]}\n")


ENVIRONMENTS["laylearn/Ers7Joints-v0"] = Ers7JointsEnv
if _gym is not None and "laylearn/Ers7Joints-v0" not in _gym.registry:  # pragma: no cover
    _gym.register(id="laylearn/Ers7Joints-v0", entry_point=f"{__name__}:Ers7JointsEnv",
                  max_episode_steps=None)


class Ers7JointsVectorEnv:
    """``num_envs`` Ers7Joints-v0 robots stepped together, their physics on C++ threads.

    Gymnasium's vector API (``gymnasium.vector.VectorEnv`` when Gymnasium is importable): batched
    ``observation_space`` (num_envs, 25) and ``action_space`` (num_envs, 16), and
    ``single_observation_space`` / ``single_action_space`` as Ers7Joints-v0's.
    ``reset(seed=s)`` seeds robot i with ``s + i`` (a list seeds each its own), as Gymnasium's
    SyncVectorEnv does, so robot i's episode is exactly Ers7JointsEnv's after ``reset(seed=s+i)``
    with the same actions, whatever ``threads``. ``step(actions)`` returns ``(obs, rewards,
    terminations, truncations, infos)`` as arrays; ``infos`` holds ``captured``, ``fallen``,
    ``frames`` and ``time_s`` arrays, each with its ``_``-prefixed mask (all True). A robot whose
    episode ended is reset at its next step (Gymnasium's next-step autoreset,
    ``metadata["autoreset_mode"]``): that step ignores its action and returns its new first
    observation, reward 0, and neither flag. ``threads`` (default: 2) bounds the C++ threads one
    step uses; ``render_mode="rgb_array"``: ``render()`` returns one picture per robot.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 125, "autoreset_mode": "NextStep"}

    def __init__(self, num_envs: int = 2, frame_skip: int = 1, max_frames: int = 1250,
                 threads: int = 2, render_mode: Optional[str] = None, width: int = 480,
                 height: int = 360, camera: str = "follow"):
        if num_envs < 1 or threads < 1:
            raise ValueError("num_envs and threads: whole numbers >= 1")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: one of {self.metadata['render_modes']} or None, "
                             f"not {render_mode!r}")
        self.envs = [Ers7JointsEnv(render_mode=render_mode, frame_skip=frame_skip,
                                   max_frames=max_frames, width=width, height=height,
                                   camera=camera) for _ in range(int(num_envs))]
        self.num_envs, self.threads = int(num_envs), int(threads)
        self.frame_skip, self.max_frames = int(frame_skip), int(max_frames)
        self.render_mode = render_mode
        self.metadata = {**type(self).metadata, "render_fps": 125 / self.frame_skip}
        one = self.envs[0]
        self.single_action_space = one.action_space
        self.single_observation_space = one.observation_space
        n = self.num_envs
        self.action_space = Box(low=np.tile(one.action_space.low, (n, 1)),
                                high=np.tile(one.action_space.high, (n, 1)), dtype=np.float64)
        self.observation_space = Box(low=-np.inf, high=np.inf, shape=(n, 25), dtype=np.float64)
        self._R = one._R
        self._stepper = one._R.JointsStepper(threads=min(self.threads, self.num_envs))
        self._ended = None

    @property
    def unwrapped(self):
        return self

    def reset(self, *, seed=None, options: Optional[dict] = None):
        if options:
            raise ValueError(f"reset takes no options, not {options!r}")
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: an int or {self.num_envs} seeds, not {len(seeds)}")
        obs, infos = [], []
        for env, s in zip(self.envs, seeds):
            o, i = env.reset(seed=s)
            obs.append(o)
            infos.append(i)
        self._cameras = [e._camera for e in self.envs]
        self._frames = np.zeros(self.num_envs, dtype=np.int64)
        self._ended = np.zeros(self.num_envs, dtype=bool)
        return np.stack(obs), {"ball": [i["ball"] for i in infos],
                               "torso": [i["torso"] for i in infos]}

    def step(self, actions):
        if self._ended is None:
            raise RuntimeError("step() before reset()")
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.num_envs, 16):
            raise ValueError(f"actions of shape ({self.num_envs}, 16), not {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("an action with a non-finite value")
        n = self.num_envs
        obs = np.empty((n, 25))
        rewards = np.zeros(n)
        captured = np.zeros(n, dtype=bool)
        fallen = np.zeros(n, dtype=bool)
        truncated = np.zeros(n, dtype=bool)
        time_s = np.zeros(n)
        ended = self._ended
        if ended.any():  # next-step autoreset: each generator goes on from its seed
            for i in np.flatnonzero(ended):
                obs[i], _ = self.envs[i].reset()
            self._cameras = [e._camera for e in self.envs]
            self._frames[ended] = 0
        live = np.flatnonzero(~ended)
        if live.size:
            whole = live.size == n
            cameras = self._cameras if whole else [self._cameras[i] for i in live]
            r = self._stepper.step(cameras, a if whole else a[live], self.frame_skip,
                                   (self.max_frames - self._frames[live]).tolist())
            self._frames[live] += r["frames"]
            captured[live], fallen[live] = r["captured"], r["fallen"]
            rewards[live] = r["walked_m"] + r["captured"]
            truncated[live] = ~(r["captured"] | r["fallen"]) & (self._frames[live] >= self.max_frames)
            obs[live] = r["observation"]
            time_s[live] = r["time_s"]
        terminated = captured | fallen
        self._ended = terminated | truncated
        for i in live:  # the sub-environments' own bookkeeping, for render() and a direct step()
            self.envs[i]._frames = int(self._frames[i])
            self.envs[i]._over = bool(self._ended[i])
        mask = np.ones(n, dtype=bool)
        infos = {"captured": captured, "_captured": mask, "fallen": fallen, "_fallen": mask,
                 "frames": self._frames.copy(), "_frames": mask, "time_s": time_s, "_time_s": mask}
        return obs, rewards, terminated, truncated, infos

    def render(self):
        if self.render_mode is None or self._ended is None:
            return None
        return tuple(e.render() for e in self.envs)

    def close(self):
        for e in self.envs:
            e.close()

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False


if _gym is not None and hasattr(_gym, "vector"):  # pragma: no cover - depends on the machine
    Ers7JointsVectorEnv = type("Ers7JointsVectorEnv", (Ers7JointsVectorEnv, _gym.vector.VectorEnv),
                               {"__doc__": Ers7JointsVectorEnv.__doc__})
