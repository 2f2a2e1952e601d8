"""laylearn: layered learning of robot skills, from Python (docs/python.md).

The C++ library's learners, tasks and learning runs: ``make_learner`` (ask/tell over numpy
arrays), ``make_task`` and ``register_task`` (a Python callable as a task), ``learn`` and ``run``
(what ``laylearn learn`` and ``laylearn run`` do) and the readers of run directories (``Run``,
``Stack``).
"""
import os as _os

from . import _paths

# Installed, the package's data folder (models/, configs/) is its prefix's share/laylearn; the
# running program is python3, so the library's own rule (core/data_dir.hpp) cannot find it.
# LAYLEARN_DATA_DIR, when set and not empty, still wins.
if _paths.DATA_DIR and not _os.environ.get("LAYLEARN_DATA_DIR") and _os.path.isdir(_paths.DATA_DIR):
    _os.environ["LAYLEARN_DATA_DIR"] = _paths.DATA_DIR

from ._laylearn import (  # noqa: E402
    InputError,
    Learner,
    ParameterSpace,
    RobotFailure,
    Seed,
    StopRequested,
    Task,
    TrialOutcome,
    data_dir,
    dumps,
    learner_names,
    make_learner,
    make_task,
    python_task_names,
    read_jsonl,
    read_yaml,
    register_learner,
    register_task,
    task_names,
)
from .runs import (  # noqa: E402
    LearnResult,
    Run,
    Stack,
    StackResult,
    learn,
    program,
    report,
    reproduce,
    run,
)

__all__ = [
    "InputError", "Learner", "ParameterSpace", "RobotFailure", "Seed", "StopRequested", "Task",
    "TrialOutcome", "data_dir", "dumps", "learner_names", "make_learner", "make_task", "python_task_names",
    "read_jsonl", "read_yaml", "register_learner", "register_task", "task_names",
    "LearnResult", "Run", "Stack", "StackResult", "learn", "program", "report", "reproduce", "run",
]
