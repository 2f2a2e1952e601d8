"""95% intervals for the scripts' tables, from the program itself: `laylearn stats` (src/cli/
stats_command.cpp) prints the intervals of src/core/stats.hpp, so a script's interval is the
reports' to the last bit, with no second copy of the rule or of the t quantile in Python.

The program is the one named by use_program(PATH) (the scripts pass their --laylearn), else the
environment's LAYLEARN, else build/release/src/cli/laylearn of this source tree.
"""
import json
import os
import subprocess
import sys

_program = None


def use_program(path):
    """Take the intervals from the laylearn program at `path`."""
    global _program
    _program = path


def program():
    """The laylearn program the intervals come from."""
    if _program:
        return _program
    if os.environ.get("LAYLEARN"):
        return os.environ["LAYLEARN"]
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "release", "src",
                        "cli", "laylearn")


def _stats(args, stdin=None):
    exe = program()
    if not os.access(exe, os.X_OK):
        print(f"{sys.argv[0]}: the intervals come from `laylearn stats`, and {exe} is not an "
              f"executable program (build it with scripts/build.sh, or name it with --laylearn or "
              f"LAYLEARN)", file=sys.stderr)
        sys.exit(2)
    run = subprocess.run([exe, "stats"] + args, input=stdin, capture_output=True, text=True)
    if run.returncode != 0:
        raise ValueError(f"laylearn stats {' '.join(args[:1])}: {run.stderr.strip()}")
    return json.loads(run.stdout)


def t95(df):
    """The 0.975 quantile of Student's t with df > 0 degrees of freedom."""
    if df <= 0:
        raise ValueError(f"t95: degrees of freedom must be positive, got {df}")
    return _stats(["t-quantile", repr(float(df))])["t"]


def mean_ci95(xs):
    """(mean, [lo, hi]): the mean and its 95% t-interval; one sample gives [mean, mean]."""
    # repr() is the shortest text that reads back as the same double, so nothing is rounded.
    r = _stats(["mean"], "\n".join(repr(float(x)) for x in xs) + "\n")
    return r["mean"], (r["ci95"] if r["ci95"] is not None else [r["mean"], r["mean"]])


def wilson95(successes, trials):
    """[lo, hi]: Wilson's 95% score interval of successes out of trials."""
    return _stats(["wilson", str(int(successes)), str(int(trials))])["ci95"]
