#!/usr/bin/env python3
"""Why capture attempts fail: tabulates ball-acquisition attempts from trial records and traces.

Usage: scripts/acquisition_attempts.py RECORDS.jsonl... [--trace TRACE.jsonl]...

RECORDS are the per-trial files of `laylearn acquisition evaluate --trials-out` (docs/acquisition.md,
"Per-trial records"; scripts/acquisition_landscape.py writes one per point). For the trials that
reached the capture motion it prints, per file and pooled, success per attempt against the error
of the perceived BallAngle at the attempt (perceived minus true, both from the neck base), split by
whether the ball's blob was cut by the image edge, and against the true angle and distance.

A TRACE is the per-frame file of `laylearn acquisition evaluate --trace`. For every capture attempt
in it, it prints where the ball was in the robot's frame (x ahead, y to the left, mm, from the
torso centre, which the trace's robot pose gives) when the head began to come down and when the
tilt sensor gave its verdict, and the tilt then: how far the head's descent carried the ball.

Reads only; writes nothing. Exit status 2 on a missing or malformed file.
"""
import argparse
import json
import math
import statistics
import sys


def fail(message):
    print(f"acquisition_attempts: {message}", file=sys.stderr)
    sys.exit(2)


def read_jsonl(path, required):
    try:
        with open(path, encoding="utf-8") as f:
            lines = [line for line in f if line.strip()]
    except OSError as e:
        fail(f"{path}: cannot read: {e.strerror}")
    rows = []
    for n, line in enumerate(lines, 1):
        try:
            row = json.loads(line)
        except json.JSONDecodeError as e:
            fail(f"{path}:{n}: not JSON: {e.msg}")
        missing = [k for k in required if k not in row]
        if missing:
            fail(f"{path}:{n}: expected keys {', '.join(required)}; missing {', '.join(missing)}")
        rows.append(row)
    return rows


RECORD_KEYS = ["success", "attempted"]
ATTEMPT_KEYS = ["attempt_percept_angle_deg", "attempt_true_angle_deg", "attempt_true_distance_mm",
                "attempt_percept_at_image_edge"]


def attempts_of(path):
    out = []
    for n, r in enumerate(read_jsonl(path, RECORD_KEYS), 1):
        if not r["attempted"]:
            continue
        missing = [k for k in ATTEMPT_KEYS if k not in r]
        if missing:
            fail(f"{path}:{n}: an attempted trial without {', '.join(missing)}")
        out.append(r)
    return out


def rate(rows):
    k = sum(1 for r in rows if r["success"])
    return f"{k}/{len(rows)} = {100.0 * k / len(rows):.0f}%" if rows else "-"


def angle_error(r):
    return r["attempt_percept_angle_deg"] - r["attempt_true_angle_deg"]


def binned(rows, key, edges, label):
    print(f"| {label} | attempts | success per attempt |")
    print("|---|---|---|")
    for lo, hi in zip(edges, edges[1:]):
        sel = [r for r in rows if lo <= key(r) < hi]
        if sel:
            print(f"| [{lo}, {hi}) | {len(sel)} | {rate(sel)} |")
    print()


def summarise(name, rows):
    if not rows:
        print(f"{name}: no attempts\n")
        return
    errors = [abs(angle_error(r)) for r in rows]
    edge = [r for r in rows if r["attempt_percept_at_image_edge"]]
    whole = [r for r in rows if not r["attempt_percept_at_image_edge"]]
    sd = statistics.pstdev([angle_error(r) for r in rows]) if len(rows) > 1 else 0.0
    print(f"{name}: {len(rows)} attempts, {rate(rows)} captured; BallAngle error at the attempt: "
          f"median |error| {statistics.median(errors):.1f} deg, sd {sd:.1f} deg; "
          f"blob cut by the image edge {len(edge)} ({rate(edge)}), whole {len(whole)} ({rate(whole)})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("records", nargs="*", help="per-trial records (--trials-out files)")
    ap.add_argument("--trace", action="append", default=[], help="a per-frame trace (--trace file)")
    a = ap.parse_args()
    if not a.records and not a.trace:
        fail("give trial records, --trace files, or both")

    pooled = []
    for path in a.records:
        rows = attempts_of(path)
        summarise(path, rows)
        pooled += rows
    if len(a.records) > 1:
        summarise("pooled", pooled)
    if pooled:
        print()
        for edge, label in ((True, "cut by the image edge"), (False, "whole in the image")):
            sel = [r for r in pooled if r["attempt_percept_at_image_edge"] == edge]
            print(f"Blob {label}:\n")
            binned(sel, lambda r: abs(angle_error(r)), [0, 5, 10, 20, 40, 180],
                   "abs(perceived - true BallAngle), deg")
        binned(pooled, lambda r: abs(r["attempt_true_angle_deg"]), [0, 5, 10, 15, 20, 25, 30, 40, 60, 180],
               "abs(true BallAngle), deg")
        binned(pooled, lambda r: r["attempt_true_distance_mm"], [0, 60, 65, 70, 75, 80, 85, 90, 100, 120, 1000],
               "true BallDistance, mm")

    for path in a.trace:
        frames = read_jsonl(path, ["t", "trial", "robot", "ball", "head", "percept", "state", "events"])
        print(f"{path}: capture attempts, ball in the robot's frame (x ahead, y left, mm from the torso centre)\n")
        print("| trial | verdict | at the attempt (x, y) | perceived angle, distance | at the verdict (x, y) | lateral shift | tilt |")
        print("|---|---|---|---|---|---|---|")
        start = None
        for f in frames:
            r, b = f["robot"], f["ball"]
            h = math.radians(r["heading_deg"])
            dx, dy = b["x_mm"] - r["x_mm"], b["y_mm"] - r["y_mm"]
            rel = (dx * math.cos(h) + dy * math.sin(h), -dx * math.sin(h) + dy * math.cos(h))
            if "capture_attempt" in f["events"]:
                start = (f["trial"], rel, f["percept"])
            verdict = "success" if "success" in f["events"] else "failure" if "failure" in f["events"] else None
            if start and verdict:
                trial, at, p = start
                print(f"| {trial} | {verdict} | ({at[0]:.0f}, {at[1]:.0f}) | {p['angle_deg']:.1f} deg, "
                      f"{p['distance_mm']:.0f} mm | ({rel[0]:.0f}, {rel[1]:.0f}) | {rel[1] - at[1]:+.0f} | "
                      f"{f['head']['tilt_deg']:.1f} |")
                start = None
        print()


if __name__ == "__main__":
    main()
