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
                 (robot/capture_motion.hpp): the neck-tilt target at or below -70 deg while the
                 joint stalls above -70 deg, the ball's centre 40 to 160 mm in front of the torso
                 origin and within 60 mm of its midline; the episode then terminates
    terminated   captured, or the robot fell (no reward for that step beyond what it walked)
    truncated    after ``max_frames`` frames (default 1250: 10 s)
    reset        the robot at a random place and heading of the field's own half (x from -1500
                 to -500 mm, y from -500 to 500, heading -30 to 30 deg) in the default stance,
                 the ball 300 to 700 mm ahead within 20 deg of its heading, both drawn from the
                 environment's generator (a seeded reset fixes the episode); the camera's noise
                 is seeded from it too
    """

    metadata = {"render_modes": ["ansi"]}

    def __init__(self, render_mode: Optional[str] = None, frame_skip: int = 1,
                 max_frames: int = 1250):
        from . import robot as _robot
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: one of {self.metadata['render_modes']} or None, "
                             f"not {render_mode!r}")
        if frame_skip < 1 or max_frames < 1:
            raise ValueError("frame_skip and max_frames: whole numbers >= 1")
        self.render_mode = render_mode
        self.frame_skip = int(frame_skip)
        self.max_frames = int(max_frames)
        self._R = _robot
        self.robot = _robot.Robot("field")
        self.action_space = Box(low=_robot.JOINT_LOWER_DEG, high=_robot.JOINT_UPPER_DEG,
                                dtype=np.float64)
        self.observation_space = Box(low=-np.inf, high=np.inf, shape=(25,), dtype=np.float64)
        self._tilt = _robot.JOINTS.index("neck_tilt")
        self._camera = None
        self._percept = None

    def _observation(self):
        r = self.robot
        pose, vel = r.torso_pose, r.torso_velocity
        p = self._percept
        seen = bool(p and p["seen"])
        return np.concatenate([
            r.joint_angles,
            [pose["roll_deg"], pose["pitch_deg"], pose["heading_deg"],
             vel["forward_mm_s"], vel["left_mm_s"], vel["yaw_rate_deg_s"],
             1.0 if seen else 0.0, p["angle_deg"] if seen else 0.0,
             p["distance_mm"] if seen else 0.0]]).astype(np.float64)

    def _captured(self) -> bool:
        r = self.robot
        x, y, _ = r.ball_in_body_mm
        return bool(r.targets[self._tilt] <= -70 and r.joint_angles[self._tilt] > -70
                    and 40 <= x <= 160 and abs(y) <= 60)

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
        self._percept = self._camera.observe()
        self._frames = 0
        return self._observation(), {"ball": self.robot.ball, "torso": self.robot.torso_pose}

    def step(self, action):
        if self._camera is None:
            raise RuntimeError("step() before reset()")
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (16,):
            raise ValueError(f"an action of 16 joint targets, not shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("an action with a non-finite value")
        walked = 0.0
        captured = fallen = False
        self.robot.step(a)
        for k in range(self.frame_skip):
            if k:
                self.robot.step()
            walked += self.robot.torso_velocity["forward_mm_s"] * self._R.FRAME_SECONDS / 1000
            if self._camera.due:
                self._percept = self._camera.observe()
            self._frames += 1
            captured, fallen = self._captured(), self.robot.fallen
            if captured or fallen or self._frames >= self.max_frames:
                break
        reward = float(walked + (1.0 if captured else 0.0))
        terminated = bool(captured or fallen)
        truncated = bool(not terminated and self._frames >= self.max_frames)
        info = {"captured": captured, "fallen": fallen, "time_s": self.robot.time_s,
                "frames": self._frames}
        return self._observation(), reward, terminated, truncated, info

    def render(self):
        if self.render_mode != "ansi" or self._camera is None:
            return None
        p = self.robot.torso_pose
        return (f"t={self.robot.time_s:.3f} s torso=({p['x_mm']:.0f}, {p['y_mm']:.0f}) mm "
                f"heading={p['heading_deg']:.1f} deg ball={self.robot.ball_in_body_mm[:2]}\n")


ENVIRONMENTS["laylearn/Ers7Joints-v0"] = Ers7JointsEnv
if _gym is not None and "laylearn/Ers7Joints-v0" not in _gym.registry:  # pragma: no cover
    _gym.register(id="laylearn/Ers7Joints-v0", entry_point=f"{__name__}:Ers7JointsEnv",
                  max_episode_steps=None)
