#!/usr/bin/env python3
"""The noise-free score each upper layer of configs/overlapping-quadratic.yaml reached.

    for s in 1 2 3 4 5; do laylearn run configs/overlapping-quadratic.yaml --out runs/oq$s --seed $s; done
    scripts/overlapping_quadratic.py runs/oq1 runs/oq2 runs/oq3 runs/oq4 runs/oq5

The upper task's noise-free value at (x, y) on the lower policy (a, b) is
-((x - (1 + a))^2 + (y - b)^2 + a^2 + b^2); its optimum is 0 at (1, 0, 0, 0). The sequential
layer `top` is evaluated with the bottom layer's frozen (a, b), `top_reopened` with the (a, b) it
learned (its lower.a, lower.b), `bottom_refined` at top's (x, y) with the (a, b) it refined (whose
best is -((x - 1)^2 + y^2) / 2, printed as its ceiling), `top_on_refined` with the refined
(a, b); `joined` (the seam) with its own x and refined a, top_alone's held y and the bottom
layer's b (whose best is -((y - b)^2 + b^2)), beside top_alone simply handed the bottom layer;
`top_concurrent` by its own objective, the upper value plus the bottom task's -((a - 3)^2 +
(b + 2)^2) at its a and b (whose best is -6.5).
Prints a Markdown table, one row per run, and the trials each form's layers used.
"""
import sys

import yaml


def load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def value(x, y, a, b):
    return -((x - (1 + a)) ** 2 + (y - b) ** 2 + a * a + b * b)


def main(dirs):
    print("| run | bottom (a, b) | sequential `top` | re-opened `top_reopened` (its a, b) "
          "| refined `bottom_refined` (a, b; ceiling) | `top_on_refined` "
          "| `top_alone` handed bottom | seam `joined` (ceiling) "
          "| concurrent `top_concurrent`: upper + bottom = sum (its a, b) |")
    print("|---|---|---|---|---|---|---|---|---|")
    trials = {}
    for d in dirs:
        r = {n: load(f"{d}/layers/{n}/result.yaml")
             for n in ("bottom", "top", "top_reopened", "bottom_refined", "top_on_refined",
                       "top_alone", "joined", "top_concurrent")}
        for n, res in r.items():
            trials[n] = res["trials"]
        bottom, top, reopened = r["bottom"]["policy"], r["top"]["policy"], r["top_reopened"]["policy"]
        refined = load(f"{d}/layers/bottom_refined/parts/bottom.yaml")["policy"]
        again = r["top_on_refined"]["policy"]
        seq = value(top["x"], top["y"], bottom["a"], bottom["b"])
        ovl = value(reopened["x"], reopened["y"], reopened["lower.a"], reopened["lower.b"])
        ref = value(top["x"], top["y"], refined["a"], refined["b"])
        ceiling = -((top["x"] - 1) ** 2 + top["y"] ** 2) / 2
        rel = value(again["x"], again["y"], refined["a"], refined["b"])
        alone = r["top_alone"]["policy"]
        joined = load(f"{d}/layers/joined/parts/joined.yaml")["policy"]
        joined_bottom = load(f"{d}/layers/joined/parts/bottom.yaml")["policy"]
        plugged = value(alone["x"], alone["y"], bottom["a"], bottom["b"])
        seam = value(joined["x"], joined["y"], joined_bottom["a"], joined_bottom["b"])
        seam_ceiling = -((alone["y"] - bottom["b"]) ** 2 + bottom["b"] ** 2)
        c = r["top_concurrent"]["policy"]
        c_upper = value(c["x"], c["y"], c["lower.a"], c["lower.b"])
        c_lower = -((c["lower.a"] - 3) ** 2 + (c["lower.b"] + 2) ** 2)
        print(f"| {d} | ({bottom['a']:.2f}, {bottom['b']:.2f}) | {seq:.3f} | {ovl:.3f} "
              f"({reopened['lower.a']:.2f}, {reopened['lower.b']:.2f}) | {ref:.3f} "
              f"({refined['a']:.2f}, {refined['b']:.2f}; {ceiling:.3f}) | {rel:.3f} "
              f"| {plugged:.3f} | {seam:.3f} ({seam_ceiling:.3f}) "
              f"| {c_upper:.3f} + {c_lower:.3f} = {c_upper + c_lower:.3f} "
              f"({c['lower.a']:.2f}, {c['lower.b']:.2f}) |")
    print()
    print("trials per layer (final evaluations included): " +
          ", ".join(f"{n} {t}" for n, t in trials.items()))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
