#!/usr/bin/env python3
"""The noise-free score each upper layer of configs/overlapping-quadratic.yaml reached.

    for s in 1 2 3 4 5; do laylearn run configs/overlapping-quadratic.yaml --out runs/oq$s --seed $s; done
    scripts/overlapping_quadratic.py runs/oq1 runs/oq2 runs/oq3 runs/oq4 runs/oq5

The upper task's noise-free value at (x, y) on the lower policy (a, b) is
-((x - (1 + a))^2 + (y - b)^2 + a^2 + b^2); its optimum is 0 at (1, 0, 0, 0). The sequential
layer `top` is evaluated with the bottom layer's frozen (a, b), `top_reopened` with the (a, b) it
learned (its lower.a, lower.b). Prints a Markdown table, one row per run.
"""
import sys

import yaml


def policy(path):
    with open(path) as f:
        return yaml.safe_load(f)["policy"]


def value(x, y, a, b):
    return -((x - (1 + a)) ** 2 + (y - b) ** 2 + a * a + b * b)


def main(dirs):
    print("| run | bottom (a, b) | sequential `top` | overlapping `top_reopened` (its a, b) |")
    print("|---|---|---|---|")
    for d in dirs:
        bottom = policy(f"{d}/layers/bottom/result.yaml")
        top = policy(f"{d}/layers/top/result.yaml")
        reopened = policy(f"{d}/layers/top_reopened/result.yaml")
        seq = value(top["x"], top["y"], bottom["a"], bottom["b"])
        ovl = value(reopened["x"], reopened["y"], reopened["lower.a"], reopened["lower.b"])
        print(f"| {d} | ({bottom['a']:.2f}, {bottom['b']:.2f}) | {seq:.3f} | {ovl:.3f} "
              f"({reopened['lower.a']:.2f}, {reopened['lower.b']:.2f}) |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
