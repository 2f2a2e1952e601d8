#!/usr/bin/env python3
"""The tables of docs/results/overlapping.md from run.sh's and refine.sh's output folder, and
with --figure SVG its bar chart (gnuplot).

    /usr/bin/python3 docs/results/overlapping/summarise.py OUT [--figure docs/figures/overlapping-success.svg]

Per seed: each learned policy's success on the same 500 fresh trials (seed 1901) with the
program's own 95% Wilson interval, the body heights it walks on and that gait's speed over 30
traversals (seed 2); then the paired differences over the five seeds, mean and 95% t-interval
(scripts/t_interval.py, the rule of src/core/stats.hpp).
"""
import json
import os
import subprocess
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "scripts"))
from t_interval import mean_ci95  # noqa: E402


def load_json(path):
    with open(path) as f:
        return json.load(f)


def heights(path):
    with open(path) as f:
        p = yaml.safe_load(f)["policy"]
    return p["front_body_height"], p["rear_body_height"]


def rate(e):
    lo, hi = e["ci95"]
    return f"{100 * e['success_rate']:.1f}% [{100 * lo:.1f}, {100 * hi:.1f}]"


def figure(rows, svg):
    """Grouped bars: per seed, each policy's success with its Wilson interval."""
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "success.dat")
        with open(data, "w") as f:
            for seed, cells in rows:
                f.write(f"{seed}")
                for e in cells + [None] * (4 - len(cells)):
                    if e is None:
                        f.write(" NaN NaN NaN")
                    else:
                        f.write(f" {100 * e['success_rate']} {100 * e['ci95'][0]} {100 * e['ci95'][1]}")
                f.write("\n")
        script = f"""
set terminal svg size 820,430 font 'sans,12' background '#ffffff'
set output '{svg}'
set title "Ball acquisition on the reproduction's gait A: 500 fresh trials per learned policy"
set ylabel 'success (%)'
set xlabel 'seed'
set yrange [0:100]
set grid ytics
set key below maxrows 2 width 2
set style data histogram
set style histogram errorbars gap 1 lw 1
set style fill solid 0.8 border -1
plot '{data}' using 2:3:4:xtic(1) title 'sequential (gait frozen)' lc rgb '#8c8c8c', \
     '' using 5:6:7 title 'body heights re-opened' lc rgb '#2b7bba'"""
        if any(cells[2] is not None for _, cells in rows):
            script += ", '' using 8:9:10 title 'body heights refined, policy held' lc rgb '#e08214'"
        if any(len(cells) > 3 and cells[3] is not None for _, cells in rows):
            script += (", '' using 11:12:13 title 'concurrent: re-opened, + 0.002 x mm/s' "
                       "lc rgb '#1a9641'")
        script += "\n"
        subprocess.run(["gnuplot"], input=script, text=True, check=True)


def main(out, svg=None):
    ev = os.path.join(out, "evaluations")
    gait_a = "docs/results/reproduction/layers/gait_A/result.yaml"
    speed_a = load_json(os.path.join(ev, "speed-A.json"))["speed_mm_s_mean"]
    initial = load_json(os.path.join(ev, "initial.json"))
    fa, ra = heights(gait_a)
    print(f"gait A: front / rear {fa:.2f} / {ra:.2f} cm, {speed_a:.0f} mm/s; the initial "
          f"acquisition policy on it: {rate(initial)}, ball under the robot "
          f"{initial['ball_under_robot']}, falls {initial['falls']}, time-outs {initial['timeouts']}")
    print()
    print("| seed | sequential | re-opened | its front / rear height (cm) | its gait's speed (mm/s) "
          "| difference | refined (the sequential policy held) | its front / rear (cm) "
          "| its speed (mm/s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    diffs, ref_diffs, speed_loss, ref_loss, under = [], [], [], [], []
    ref_vs_re = []
    failures = []
    bars = []
    for s in range(1, 6):
        seq_p, re_p = os.path.join(ev, f"seq-{s}.json"), os.path.join(ev, f"reopen-{s}.json")
        if not (os.path.exists(seq_p) and os.path.exists(re_p)):
            continue
        seq, re = load_json(seq_p), load_json(re_p)
        f, r = heights(os.path.join(out, f"reopen-{s}", "parts", "gait.yaml"))
        sp = load_json(os.path.join(ev, f"speed-reopen-{s}.json"))["speed_mm_s_mean"]
        d = re["success_rate"] - seq["success_rate"]
        diffs.append(d)
        speed_loss.append(sp - speed_a)
        under.append((seq["ball_under_robot"], re["ball_under_robot"]))
        row = (f"| {s} | {rate(seq)} | {rate(re)} | {f:.2f} / {r:.2f} | {sp:.0f} "
               f"| {100 * d:+.1f} |")
        ref_p = os.path.join(ev, f"refine-{s}.json")
        ref = load_json(ref_p) if os.path.exists(ref_p) else None
        con_p = os.path.join(ev, f"concurrent-{s}.json")
        con = load_json(con_p) if os.path.exists(con_p) else None
        bars.append((s, [seq, re, ref, con]))
        failures.append((s, seq, re, ref))
        if ref is not None:
            ref_vs_re.append(ref["success_rate"] - re["success_rate"])
            rf, rr = heights(os.path.join(out, f"refine-{s}", "parts", "gait.yaml"))
            rsp = load_json(os.path.join(ev, f"speed-refine-{s}.json"))["speed_mm_s_mean"]
            ref_diffs.append(ref["success_rate"] - seq["success_rate"])
            ref_loss.append(rsp - speed_a)
            row += f" {rate(ref)} | {rf:.2f} / {rr:.2f} | {rsp:.0f} |"
        else:
            row += " | | |"
        print(row)
    print()

    def line(name, xs, scale, unit):
        if len(xs) < 2:
            return
        m, (lo, hi) = mean_ci95([scale * x for x in xs])
        print(f"- {name}: {m:+.1f} {unit}, 95% t-interval [{lo:+.1f}, {hi:+.1f}] over {len(xs)} seeds")

    line("re-opened minus sequential, success", diffs, 100, "points")
    line("refined minus sequential, success", ref_diffs, 100, "points")
    line("refined minus re-opened, success", ref_vs_re, 100, "points")
    line("the re-opened gait's speed minus gait A's", speed_loss, 1, "mm/s")
    line("the refined gait's speed minus gait A's", ref_loss, 1, "mm/s")
    print()
    print("| arm | seed | time-outs | falls | ball under the robot | captures under the chin "
          "| robot s / trial |")
    print("|---|---|---|---|---|---|---|")

    def fail_row(arm, seed, e):
        print(f"| {arm} | {seed} | {e['timeouts']} | {e['falls']} | {e['ball_under_robot']} "
              f"| {e['captures_under_chin']} | {e['robot_seconds'] / e['trials']:.1f} |")

    fail_row("initial policy on gait A", "", initial)
    for arm, k in (("sequential", 1), ("re-opened", 2), ("refined", 3)):
        for row in failures:
            if row[k] is not None:
                fail_row(arm, row[0], row[k])
    con_rows = [(seed, cells) for seed, cells in bars if cells[3] is not None]
    if con_rows:
        print()
        print("| seed | concurrent | its front / rear (cm) | its speed (mm/s) | against sequential "
              "| against re-opened |")
        print("|---|---|---|---|---|---|")
        c_seq, c_re, c_speed = [], [], []
        for seed, (seq, re, _, con) in con_rows:
            cf, cr = heights(os.path.join(out, f"concurrent-{seed}", "parts", "gait.yaml"))
            csp = load_json(os.path.join(ev, f"speed-concurrent-{seed}.json"))["speed_mm_s_mean"]
            c_seq.append(con["success_rate"] - seq["success_rate"])
            c_re.append(con["success_rate"] - re["success_rate"])
            c_speed.append(csp - speed_a)
            print(f"| {seed} | {rate(con)} | {cf:.2f} / {cr:.2f} | {csp:.0f} "
                  f"| {100 * c_seq[-1]:+.1f} | {100 * c_re[-1]:+.1f} |")
        line("concurrent minus sequential, success", c_seq, 100, "points")
        line("concurrent minus re-opened, success", c_re, 100, "points")
        line("the concurrent gait's speed minus gait A's", c_speed, 1, "mm/s")
        print()
        for seed, (_, _, _, con) in con_rows:
            fail_row("concurrent", seed, con)
    if svg:
        figure(bars, svg)


if __name__ == "__main__":
    if len(sys.argv) not in (2, 4) or (len(sys.argv) == 4 and sys.argv[2] != "--figure"):
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[3] if len(sys.argv) == 4 else None)
