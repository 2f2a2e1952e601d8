#!/usr/bin/env python3
"""The Python binding's overhead on ask+tell (issue 21, "Measures"; docs/python.md).

One iteration of the policy gradient with Kohl & Stone's gait setting (t = 15 policies of 12
parameters), asked and told from Python through laylearn.make_learner, against the same calls
in C++ (bench/learn_bench.cpp's BM_PolicyGradientAskTell_t15_12dims: the same space, settings,
seed and score). The two are measured in turns, `--rounds` times, so both see the same machine.

    PYTHONPATH=build/release/python python3 bench/python_overhead.py --build build/release
"""
import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np


def python_ask_tell_us(laylearn, iterations, repetitions):
    """Median microseconds per ask+tell over `repetitions` runs of `iterations` iterations."""
    space = laylearn.ParameterSpace(
        [{"name": f"p{i}", "unit": "cm", "initial": 5, "increment": 0.35, "lower": -20,
          "upper": 20} for i in range(12)])
    pg = laylearn.make_learner("policy_gradient", space,
                               {"policies_per_iteration": 15, "include_base": False}, seed=1)
    times = []
    for _ in range(repetitions):
        t0 = time.perf_counter()
        for _ in range(iterations):
            batch = pg.ask()
            pg.tell([-float(p @ p) for p in batch])
            pg.recommend()
        times.append((time.perf_counter() - t0) / iterations * 1e6)
    return statistics.median(times)


def python_scores_us(laylearn, iterations, repetitions):
    """The part of the Python loop that is not the binding: the 15 scores computed in numpy."""
    batch = [np.full(12, 5.0) for _ in range(15)]
    times = []
    for _ in range(repetitions):
        t0 = time.perf_counter()
        for _ in range(iterations):
            [-float(p @ p) for p in batch]
        times.append((time.perf_counter() - t0) / iterations * 1e6)
    return statistics.median(times)


def cpp_ask_tell_us(bench):
    """The median of learn_bench's 10 repetitions, in microseconds."""
    out = subprocess.run([str(bench), "--benchmark_filter=BM_PolicyGradientAskTell_t15_12dims",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True)
    for b in json.loads(out.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            assert b["time_unit"] == "us"
            return b["real_time"]
    raise RuntimeError("learn_bench gave no median")


def python_frame_us(laylearn, frames, repetitions, with_env=False):
    """Median microseconds per standing 8 ms frame: Robot.step() (the same frame as C++'s
    BM_RobotStandingFrame, on its flat scene), or one Ers7Joints-v0 step holding the default
    stance (on the field, with the ball and the camera's percept)."""
    from laylearn import envs, robot
    if with_env:
        env = envs.Ers7JointsEnv(max_frames=10**9)
        env.reset(seed=0)
        env.robot.reset(0, 0, 0)
        action = robot.default_stance()
        step = lambda: env.step(action)  # noqa: E731
    else:
        r = robot.Robot("flat")  # the C++ benchmark's scene: the robot alone on a carpet plane
        r.reset(0, 0, 0)
        step = r.step
    times = []
    for _ in range(repetitions):
        t0 = time.perf_counter()
        for _ in range(frames):
            step()
        times.append((time.perf_counter() - t0) / frames * 1e6)
    return statistics.median(times)


def cpp_frame_us(bench):
    """robot_bench's BM_RobotStandingFrame, in microseconds (its reported time is ns)."""
    out = subprocess.run([str(bench), "--benchmark_filter=BM_RobotStandingFrame$",
                          "--benchmark_format=json", "--benchmark_repetitions=5"],
                         capture_output=True, text=True, check=True)
    for b in json.loads(out.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            return b["real_time"] / {"ns": 1000, "us": 1, "ms": 1e-3}[b["time_unit"]]
    raise RuntimeError("robot_bench gave no median")


TASK_CONFIG = """\
layer: q
seed: 1
robots: {robots}
task: {task}
space:
  - {{name: x, initial: 0, increment: 0.5, lower: -10, upper: 10}}
  - {{name: y, initial: 0, increment: 0.5, lower: -10, upper: 10}}
learner: {{name: policy_gradient, policies_per_iteration: 15}}
trials_per_policy: 3
budget: {{iterations: 100}}
final_trials: 3
"""


def learning_run_us_per_trial(laylearn, tmp, task, robots):
    """Wall microseconds per trial of a 100-iteration learning run (4503 trials, logs and
    checkpoints included) of a quadratic, as the C++ task or as a Python task."""
    import shutil
    f = Path(tmp) / "q.yaml"
    f.write_text(TASK_CONFIG.format(robots=robots, task=task))
    out = Path(tmp) / "run"
    shutil.rmtree(out, ignore_errors=True)
    t0 = time.perf_counter()
    r = laylearn.learn(f, out)
    return (time.perf_counter() - t0) / r.trials * 1e6


def py_quadratic(policy, trials, seed):
    v = -((policy["x"] - 3) ** 2 + (policy["y"] + 2) ** 2)
    return [(v, 1.0)] * trials


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build/release", help="the build folder")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--iterations", type=int, default=2000, help="per Python repetition")
    args = ap.parse_args()
    build = Path(args.build)
    sys.path.insert(0, str(build / "python"))
    import laylearn

    bench = build / "bench" / "learn_bench"
    rows = []
    for r in range(args.rounds):
        c = cpp_ask_tell_us(bench)
        p = python_ask_tell_us(laylearn, args.iterations, 10)
        sc = python_scores_us(laylearn, args.iterations, 10)
        rows.append((c, p, sc))
        print(f"round {r + 1}: C++ {c:.2f} us, Python {p:.2f} us (its scores {sc:.2f} us), "
              f"ratio {p / c:.2f}", flush=True)
    c = statistics.median(x[0] for x in rows)
    p = statistics.median(x[1] for x in rows)
    sc = statistics.median(x[2] for x in rows)
    frames = []
    for r in range(args.rounds):
        fc = cpp_frame_us(build / "bench" / "robot_bench")
        fp = python_frame_us(laylearn, 2000, 5)
        fe = python_frame_us(laylearn, 2000, 5, with_env=True)
        frames.append((fc, fp, fe))
        print(f"round {r + 1}: a standing frame: C++ {fc:.1f} us, Robot.step {fp:.1f} us, "
              f"Ers7Joints-v0 step {fe:.1f} us", flush=True)
    fc = statistics.median(x[0] for x in frames)
    fp = statistics.median(x[1] for x in frames)
    fe = statistics.median(x[2] for x in frames)
    import tempfile
    laylearn.register_task("bench_py_quadratic", py_quadratic)
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.rounds):
            row = [learning_run_us_per_trial(laylearn, tmp, task, robots)
                   for task in ("{name: noisy_quadratic, optimum: {x: 3, y: -2}, noise_sd: 0}",
                                "{name: bench_py_quadratic}") for robots in (1, 2)]
            runs.append(row)
            print(f"round {r + 1}: a learning run, per trial: C++ task {row[0]:.1f} us "
                  f"(2 robots {row[1]:.1f}), Python task {row[2]:.1f} us (2 robots {row[3]:.1f})",
                  flush=True)
    lr = [statistics.median(x[i] for x in runs) for i in range(4)]
    print(f"median of {args.rounds} rounds: C++ {c:.2f} us, Python {p:.2f} us per ask+tell "
          f"(15 policies of 12 parameters); Python/C++ {p / c:.2f}, overhead {p - c:.2f} us, "
          f"of which the scores in numpy {sc:.2f} us and the binding {p - c - sc:.2f} us")
    print(f"median of {args.rounds} rounds: a standing 8 ms frame: C++ {fc:.1f} us, "
          f"Robot.step {fp:.1f} us ({fp / fc:.2f}), Ers7Joints-v0 step {fe:.1f} us "
          f"({fe / fc:.2f})")
    print(f"median of {args.rounds} rounds: a learning run of the quadratic, per trial: C++ task "
          f"{lr[0]:.1f} us (2 robots {lr[1]:.1f}), Python task {lr[2]:.1f} us (2 robots "
          f"{lr[3]:.1f})")


if __name__ == "__main__":
    main()
