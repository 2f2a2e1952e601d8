#!/usr/bin/env python3
"""Evaluates every iteration's base policy of a gait learning run on fresh traversals.

Usage: scripts/gait_base_curve.py RUN_DIR [--traversals N] [--seed K] [--robots R] [--laylearn BIN]

Reads RUN_DIR/iterations.jsonl, writes each base (and the final next_base) as a gait file under
RUN_DIR/base-curve/, times it with `laylearn gait traverse` (seeds K, K+1, ... never used in
learning, which seeds from the run seed's tree), and prints a Markdown table of speed per
iteration with a 95% t-interval over the traversals. The table is also saved as
RUN_DIR/base-curve/curve.md and the numbers as curve.json.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

from policy_file import policy_text
from t_interval import mean_ci95, use_program


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run_dir")
    ap.add_argument("--traversals", type=int, default=6)
    ap.add_argument("--seed", type=int, default=1000)
    ap.add_argument("--robots", type=int, default=2)
    ap.add_argument("--laylearn", default=os.path.join(os.path.dirname(__file__), "..", "build", "release", "src", "cli", "laylearn"))
    a = ap.parse_args()
    use_program(a.laylearn)
    iterations = [json.loads(l) for l in open(os.path.join(a.run_dir, "iterations.jsonl"))]
    bases = [(it["iteration"], it["base"]) for it in iterations]
    bases.append((len(iterations), iterations[-1]["next_base"]))
    out_dir = os.path.join(a.run_dir, "base-curve")
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    for i, base in bases:
        path = os.path.join(out_dir, f"base-{i:03d}.yaml")
        with open(path, "w") as f:
            f.write(policy_text(base))
        res = subprocess.run([a.laylearn, "gait", "traverse", "--gait", path, "--traversals", str(a.traversals),
                              "--seed", str(a.seed + i), "--robots", str(a.robots), "--json"],
                             check=True, capture_output=True, text=True)
        r = json.loads(res.stdout)
        s = r["speeds_mm_s"]
        mean, ci = mean_ci95(s) if len(s) > 1 else (statistics.mean(s), [float("nan"), float("nan")])
        rows.append({"iteration": i, "speed_mm_s": mean, "ci95": ci,
                     "falls": r["falls"], "seed": a.seed + i})
        print(f"iteration {i}: {rows[-1]['speed_mm_s']:.1f} mm/s", file=sys.stderr)
    with open(os.path.join(out_dir, "curve.json"), "w") as f:
        json.dump(rows, f, indent=1)
    lines = ["| iteration | base speed (mm/s) | 95% interval | falls | seed |", "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['iteration']} | {r['speed_mm_s']:.1f} | {r['ci95'][0]:.1f} - {r['ci95'][1]:.1f} | {r['falls']} | {r['seed']} |")
    text = "\n".join(lines) + "\n"
    open(os.path.join(out_dir, "curve.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main()
