"""Learning runs and stacks from Python, and the readers of their directories.

``learn`` and ``run`` call what the ``laylearn learn`` and ``laylearn run`` commands call
(runs/learning_run.hpp, layered/stack.hpp), so the directories they write are the program's,
byte for byte (docs/run-directory.md, docs/layered-learning.md).
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional, Union

from . import _laylearn, _paths

PathLike = Union[str, os.PathLike]


def program() -> str:
    """The laylearn program this package runs as the command backend's default robot
    (``robot serve``): $LAYLEARN_PROGRAM, else the one built or installed with the package."""
    return os.environ.get("LAYLEARN_PROGRAM") or _paths.PROGRAM


class Run:
    """A learning run's directory (docs/run-directory.md), read as Python objects."""

    def __init__(self, path: PathLike):
        self.path = Path(path)
        if not self.path.is_dir():
            raise FileNotFoundError(f"{self.path}: not a run directory (no such folder)")

    def __repr__(self) -> str:
        return f"laylearn.Run({str(self.path)!r})"

    @property
    def config(self) -> dict:
        """config.yaml: the resolved config (every default filled in, the space inline)."""
        return _laylearn.read_yaml(self.path / "config.yaml")

    @property
    def space(self) -> _laylearn.ParameterSpace:
        return _laylearn.ParameterSpace(self.config["space"])

    def iterations(self) -> list:
        """iterations.jsonl: one dict per finished iteration."""
        return _laylearn.read_jsonl(self.path / "iterations.jsonl", "an iteration record")

    def trials(self) -> list:
        """trials.jsonl: one dict per trial, in the order trials finished."""
        return _laylearn.read_jsonl(self.path / "trials.jsonl", "a trial record")

    def timings(self) -> list:
        """timings.jsonl: wall-clock seconds per iteration."""
        return _laylearn.read_jsonl(self.path / "timings.jsonl", "a timing record")

    def checkpoint(self) -> dict:
        with open(self.path / "checkpoint.json", encoding="utf-8") as f:
            return json.load(f)

    @property
    def finished(self) -> bool:
        return (self.path / "result.yaml").is_file()

    def result(self) -> Optional[dict]:
        """result.yaml (the policy-file format: ``policy`` and informative keys), or None while
        the run is unfinished."""
        return _laylearn.read_yaml(self.path / "result.yaml") if self.finished else None

    @property
    def policy(self) -> Optional[dict]:
        """The learned policy {name: value}, or None while the run is unfinished."""
        r = self.result()
        return None if r is None else r["policy"]


class Stack:
    """A stack's directory (docs/layered-learning.md): experiment.yaml, manifest.json and one
    run directory per layer."""

    def __init__(self, path: PathLike):
        self.path = Path(path)
        if not self.path.is_dir():
            raise FileNotFoundError(f"{self.path}: not a stack directory (no such folder)")

    def __repr__(self) -> str:
        return f"laylearn.Stack({str(self.path)!r})"

    @property
    def experiment(self) -> dict:
        return _laylearn.read_yaml(self.path / "experiment.yaml")

    def manifest(self) -> dict:
        with open(self.path / "manifest.json", encoding="utf-8") as f:
            return json.load(f)

    @property
    def layers(self) -> dict:
        """{name: Run} in training order, for the layers begun so far."""
        out = {}
        for layer in self.manifest()["layers"]:
            d = self.path / layer["dir"]
            if d.is_dir():
                out[layer["name"]] = Run(d)
        return out


@dataclass(frozen=True)
class LearnResult:
    """What ``learn`` returns: the run and the learned policy's score over the final trials."""

    run: Run
    result_file: Path
    score: float
    score_unit: str
    iterations: int
    trials: int
    robot_seconds: float

    @property
    def policy(self) -> dict:
        return self.run.policy


@dataclass(frozen=True)
class StackResult:
    """What ``run`` returns: the stack, its layers' frozen results, the report's files."""

    stack: Stack
    layers: list = field(default_factory=list)
    report: Optional[dict] = None


def _seed(seed):
    if seed is None:
        return None
    return int(seed)


def learn(config: PathLike, out: PathLike, *, seed: Optional[int] = None,
          robots: Optional[int] = None, resume: bool = False, backend: Optional[str] = None,
          robot_command: Optional[str] = None, gait: Optional[PathLike] = None,
          progress: Union[None, bool, Callable[[str], Any]] = None,
          on_iteration: Optional[Callable[[dict], Any]] = None) -> LearnResult:
    """``laylearn learn CONFIG --out OUT [--seed S] [--robots R] [--resume] [--backend B]
    [--robot-command C] [--gait FILE]``: learns (or resumes) one layer.

    ``progress`` gets the program's progress lines (a callable such as ``print``; True: the
    process's stderr; None: dropped). ``on_iteration`` is called after every iteration's
    checkpoint with {dir, layer, iteration, trials, robot_seconds, best_score, base}; an
    exception it raises (and Ctrl-C, checked there) stops the run, resumable with
    ``resume=True``. The GIL is released while the run works; Python tasks take it per call.
    """
    s = _laylearn._learn(os.fspath(config), os.fspath(out), _seed(seed), robots, bool(resume),
                         backend, robot_command, None if gait is None else os.fspath(gait),
                         progress, on_iteration, program())
    return LearnResult(run=Run(out), result_file=Path(s["result_file"]), score=s["score"],
                       score_unit=s["score_unit"], iterations=s["iterations"],
                       trials=s["trials"], robot_seconds=s["robot_seconds"])


def run(experiment: PathLike, out: PathLike, *, seed: Optional[int] = None,
        robots: Optional[int] = None, resume: bool = False, relearn: bool = True,
        backend: Optional[str] = None, robot_command: Optional[str] = None, report: bool = True,
        progress: Union[None, bool, Callable[[str], Any]] = None,
        on_iteration: Optional[Callable[[dict], Any]] = None) -> StackResult:
    """``laylearn run EXPERIMENT --out OUT [--seed S] [--robots R] [--resume [--no-relearn]]
    ...``: learns (or resumes) a stack of layers bottom-up, then writes its report
    (``report=False``: not). A resumed stack whose experiment changed re-learns the layers it
    makes stale; ``relearn=False`` refuses instead (docs/layered-learning.md, "Stale layers")."""
    s = _laylearn._run(os.fspath(experiment), os.fspath(out), _seed(seed), robots, bool(resume),
                       bool(relearn), backend, robot_command, bool(report), progress,
                       on_iteration, program())
    return StackResult(stack=Stack(s["dir"]), layers=s["layers"], report=s["report"])


def reproduce(out: PathLike, *, plan: Optional[PathLike] = None, quick: bool = False,
              seed: Optional[int] = None, robots: Optional[int] = None, resume: bool = False,
              backend: Optional[str] = None, robot_command: Optional[str] = None,
              progress: Union[None, bool, Callable[[str], Any]] = None,
              on_iteration: Optional[Callable[[dict], Any]] = None) -> dict:
    """``laylearn reproduce --out OUT [--quick | --plan FILE] [--seed S] [--robots R]
    [--resume] ...`` (docs/reproduce.md): the paper end to end. Returns {dir, report}; the
    directory is a stack's (``Stack(out)``) with the reproduction's evaluations beside it."""
    s = _laylearn._reproduce(os.fspath(out), None if plan is None else os.fspath(plan),
                             bool(quick), _seed(seed), robots, bool(resume), backend,
                             robot_command, progress, on_iteration, program())
    return {"dir": Path(s["dir"]), "report": Path(s["report"])}


def report(dir: PathLike, progress: Union[None, bool, Callable[[str], Any]] = None) -> dict:
    """``laylearn report DIR``: writes report.md, report.json and the plots of a run or stack."""
    return _laylearn._write_report(os.fspath(dir), progress)
