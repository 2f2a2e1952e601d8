#!/bin/bash
# Issue 19, the capture's choices measured at the defaults of 2026-12-24 (only the head is
# lowered, the tilt rule at -73; docs/results/acquisition.md, "The capture of 2026-12-24").
# Two policies: Table III's initial one and random search's crawl of the 2026-12-24 comparison
# (548, 0.093, 16, 129, 145); 120 trials a point, seed 11 (every point and variant meets the
# same placements, those of docs/results/capture-motion/). Variants (task.capture):
#   default             the defaults (crouch false, captured_above_tilt_deg -73)
#   rule-70, rule-72    the tilt rule at -70 and -72
#   crouch              crouch true (the rule at -73)
#   capture-2026-12-18  crouch true and the rule at -70: the earlier defaults
# Measured with main at e372828 (run from the source tree: bash docs/results/capture-choice/run.sh
# GAIT OUT, e.g. configs/gait-learned.yaml runs/capture-choice/learned-gait).
set -e
cd "$(dirname "$0")/../../.."
GAIT=${1:-configs/gait-learned.yaml}
OUT=${2:-runs/capture-choice/learned-gait}
HERE=docs/results/capture-choice
LAYLEARN=${LAYLEARN:-build/release/src/cli/laylearn}
P=(--point "200 0.8 15 110 90" --point "548 0.093 16 129 145")
L=(--gait "$GAIT" --trials 120 --seed 11 --robots 2 --laylearn "$LAYLEARN")
nice python3 scripts/acquisition_landscape.py "$OUT-default" "${L[@]}" "${P[@]}"
for v in rule-70 rule-72 crouch capture-2026-12-18; do
  nice python3 scripts/acquisition_landscape.py "$OUT-$v" "${L[@]}" --capture "$HERE/$v.yaml" "${P[@]}"
done
