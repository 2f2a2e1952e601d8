#!/usr/bin/env python3
"""Counts, for every run of this comparison, the captures of its final evaluation (100 trials,
runs/LEARNER/seed-K/final-trials.jsonl) and how many of them had the ball under the chin
(the trial record's captured_under_chin, docs/acquisition.md)."""
import json
import pathlib

here = pathlib.Path(__file__).resolve().parent
for run in sorted(here.glob("runs/*/seed-*")):
    trials = [json.loads(line) for line in open(run / "final-trials.jsonl")]
    captures = [t for t in trials if t["value"] > 0]
    under = [t for t in captures if t["detail"].get("captured_under_chin")]
    print(f"{run.parent.name} {run.name}: {len(captures)}/{len(trials)} captures, "
          f"{len(under)} under the chin")
