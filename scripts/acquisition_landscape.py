#!/usr/bin/env python3
"""Measures ball-acquisition policies around a point, one parameter changed at a time.

Usage: scripts/acquisition_landscape.py OUT --gait FILE [--trials N] [--seed K] [--robots R]
                                        [--mode continuous|reset] [--laylearn BIN]
                                        [--capture FILE] [--point "SD SF CA CD TC"]...

Each point is a policy (slowdown_dist mm, slowdown_factor, capture_angle deg, capture_dist mm,
turn_cutoff deg). For each, writes OUT/<name>.yaml, runs
`laylearn acquisition evaluate --policy OUT/<name>.yaml --gait FILE --trials N --seed K --json
--trials-out OUT/<name>.jsonl` (every point meets the same seed, so the same first placement),
and keeps its summary as OUT/<name>.json. A point whose summary and trial file are already
there is not run again, so an interrupted sweep continues where it stopped. Prints a Markdown
table (success with its Wilson interval, the captures with the ball under the chin, attempts,
success per attempt, time-outs, falls, the median true ball distance at the attempt and, for
the captures, when the tilt was read) and saves it as OUT/landscape.md. --capture FILE is
passed on to every evaluation (the capture motion's settings, docs/acquisition.md).

Without --point, the points of docs/results/acquisition.md ("The landscape around the initial
policy") are measured: the initial policy of Table III, capture_dist from 100 to 150 mm, at
capture_dist 130 mm slowdown_factor, turn_cutoff and capture_angle in turn, and a few pairs.
"""
import argparse
import json
import os
import subprocess
import sys

from policy_file import policy_text

DEFAULT_POINTS = [
    "200 0.8 15 110 90",  # the initial policy (Table III)
    "200 0.8 15 100 90", "200 0.8 15 120 90", "200 0.8 15 130 90", "200 0.8 15 140 90",
    "200 0.8 15 150 90",  # capture_dist
    "200 0.6 15 130 90", "200 1.0 15 130 90",  # slowdown_factor at capture_dist 130
    "200 0.8 15 130 70", "200 0.8 15 130 110", "200 1.0 15 130 70",  # turn_cutoff
    "200 0.8 30 130 90", "200 0.8 45 130 90", "200 0.8 60 130 90", "200 0.8 45 110 90",  # capture_angle
    "200 0.6 30 130 90", "200 0.8 30 130 70",  # two changes together
]
NAMES = ["slowdown_dist", "slowdown_factor", "capture_angle", "capture_dist", "turn_cutoff"]


def fail(message, status=2):
    print(f"acquisition_landscape: {message}", file=sys.stderr)
    sys.exit(status)


def point_name(values):
    return "sd{}-sf{}-ca{}-cd{}-tc{}".format(*values)


def parse_point(text):
    values = text.split()
    if len(values) != 5:
        fail(f"--point: expected 5 numbers (SD SF CA CD TC), found '{text}'")
    for v in values:
        try:
            float(v)
        except ValueError:
            fail(f"--point: expected numbers, found '{v}' in '{text}'")
    return values


def done(out, name):
    try:
        with open(os.path.join(out, name + ".json")) as f:
            summary = json.load(f)
        with open(os.path.join(out, name + ".jsonl")) as f:
            lines = sum(1 for line in f if line.strip())
        return lines == summary["trials"]
    except (OSError, ValueError, KeyError):
        return False


def measure(args, values):
    name = point_name(values)
    policy = os.path.join(args.out, name + ".yaml")
    with open(policy, "w") as f:
        f.write(policy_text(dict(zip(NAMES, values))))
    summary = os.path.join(args.out, name + ".json")
    cmd = [args.laylearn, "acquisition", "evaluate", "--policy", policy, "--gait", args.gait,
           "--trials", str(args.trials), "--seed", str(args.seed), "--robots", str(args.robots),
           "--mode", args.mode, "--json", "--trials-out", os.path.join(args.out, name + ".jsonl")]
    if args.capture:
        cmd += ["--capture", args.capture]
    print(f"acquisition_landscape: {name}: {args.trials} trials", file=sys.stderr, flush=True)
    result = subprocess.run(cmd, stdout=subprocess.PIPE)
    if result.returncode != 0:
        fail(f"{' '.join(cmd)} failed with status {result.returncode}", result.returncode)
    tmp = summary + ".tmp"
    with open(tmp, "wb") as f:
        f.write(result.stdout)
    os.replace(tmp, summary)


def row(out, values):
    name = point_name(values)
    with open(os.path.join(out, name + ".json")) as f:
        s = json.load(f)
    with open(os.path.join(out, name + ".jsonl")) as f:
        trials = [json.loads(line) for line in f if line.strip()]
    attempts = [t for t in trials if t["attempted"]]
    hits = sum(t["success"] for t in attempts)
    dists = sorted(t["attempt_true_distance_mm"] for t in attempts)
    median = f"{dists[len(dists) // 2]:.0f}" if dists else "-"
    # Where the captured balls were when the tilt was read (records of older programs lack it).
    held = sorted(t["sensed_true_distance_mm"] for t in attempts
                  if t["success"] and "sensed_true_distance_mm" in t)
    median_held = f"{held[len(held) // 2]:.0f}" if held else "-"
    per_attempt = f"{100 * hits / len(attempts):.0f}%" if attempts else "-"
    under_chin = s.get("captures_under_chin", "-")  # summaries of older programs lack it
    lo, hi = s["ci95"]
    return (f"| {' | '.join(values)} | {s['successes']}/{s['trials']} = "
            f"{100 * s['success_rate']:.1f}% | [{100 * lo:.1f}, {100 * hi:.1f}] | {under_chin} | "
            f"{len(attempts)} | "
            f"{per_attempt} | {sum(t['timed_out'] for t in trials)} | {sum(t['fell'] for t in trials)} | "
            f"{median} | {median_held} | {s['robot_seconds']:.0f} |")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out")
    p.add_argument("--gait", required=True)
    p.add_argument("--trials", type=int, default=120)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--robots", type=int, default=1)
    p.add_argument("--mode", choices=["continuous", "reset"], default="continuous",
                   help="reset: every trial placed anew, so every approach starts from afar")
    p.add_argument("--laylearn", default="build/release/src/cli/laylearn")
    p.add_argument("--capture", default=None, help="the capture motion's settings (YAML map)")
    p.add_argument("--point", action="append", default=None)
    args = p.parse_args()
    if args.trials < 1:
        fail(f"--trials: expected a whole number >= 1, found {args.trials}")
    if not os.path.isfile(args.gait):
        fail(f"--gait: no such file '{args.gait}'")
    if args.capture and not os.path.isfile(args.capture):
        fail(f"--capture: no such file '{args.capture}'")
    points = [parse_point(t) for t in (args.point or DEFAULT_POINTS)]
    os.makedirs(args.out, exist_ok=True)
    for values in points:
        if not done(args.out, point_name(values)):
            measure(args, values)
    header = ("| slowdown_dist | slowdown_factor | capture_angle | capture_dist | turn_cutoff | success | "
              "95% Wilson | under the chin | attempts | success per attempt | time-outs | falls | "
              "median true distance at attempt (mm) | median true distance of a captured ball when "
              "sensed (mm) | robot s |\n" + "|---" * 15 + "|\n")
    table = header + "\n".join(row(args.out, v) for v in points) + "\n"
    tmp = os.path.join(args.out, "landscape.md.tmp")
    with open(tmp, "w") as f:
        f.write(table)
    os.replace(tmp, os.path.join(args.out, "landscape.md"))
    print(table, end="")


if __name__ == "__main__":
    main()
