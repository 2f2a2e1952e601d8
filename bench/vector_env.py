#!/usr/bin/env python3
"""Ers7Joints-v0 on n robots: the vector environment's C++ threads against stepping n single
environments from Python (docs/python.md, "Environments").

Per round, each way steps n robots for `--steps` steps of `--frame-skip` frames holding the
default stance (episodes long enough not to end), and the robot-steps per second are noted; the
ways take turns, `--rounds` times, so all see the same machine. Printed: the median over rounds
of each way's robot-steps per second, and the ratio of each to the single environments'.

    PYTHONPATH=build/release/python python3 bench/vector_env.py --robots 2 --frame-skip 1
"""
import argparse
import statistics
import time

import numpy as np

from laylearn import envs
from laylearn import robot as R


def singles(n, frame_skip, steps):
    es = [envs.Ers7JointsEnv(frame_skip=frame_skip, max_frames=10**7) for _ in range(n)]
    for i, e in enumerate(es):
        e.reset(seed=i)
    a = R.default_stance()
    t0 = time.perf_counter()
    for _ in range(steps):
        for e in es:
            e.step(a)
    return n * steps / (time.perf_counter() - t0)


def vector(n, frame_skip, steps, threads):
    v = envs.Ers7JointsVectorEnv(num_envs=n, frame_skip=frame_skip, max_frames=10**7,
                                 threads=threads)
    v.reset(seed=0)
    a = np.tile(R.default_stance(), (n, 1))
    t0 = time.perf_counter()
    for _ in range(steps):
        v.step(a)
    return n * steps / (time.perf_counter() - t0)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--robots", type=int, default=2)
    p.add_argument("--frame-skip", type=int, default=1)
    p.add_argument("--steps", type=int, default=500)
    p.add_argument("--rounds", type=int, default=5)
    args = p.parse_args()
    ways = {"single envs, a Python loop": lambda: singles(args.robots, args.frame_skip, args.steps),
            "vector env, 1 thread": lambda: vector(args.robots, args.frame_skip, args.steps, 1),
            f"vector env, {args.robots} threads":
                lambda: vector(args.robots, args.frame_skip, args.steps, args.robots)}
    rates = {k: [] for k in ways}
    for _ in range(args.rounds):
        for k, f in ways.items():
            rates[k].append(f())
    base = statistics.median(rates["single envs, a Python loop"])
    print(f"{args.robots} robots, frame_skip {args.frame_skip}, {args.steps} steps, "
          f"{args.rounds} rounds (median robot-steps/s; ratio to the single envs)")
    for k, r in rates.items():
        m = statistics.median(r)
        print(f"  {k:32s} {m:9.0f}   {m / base:5.2f}   (rounds {min(r):.0f} to {max(r):.0f})")


if __name__ == "__main__":
    main()
