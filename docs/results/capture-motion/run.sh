#!/bin/bash
# Issue 19, what the crawl's capture is (docs/results/acquisition.md, "What the crawl's capture
# is"). Four policies: Table III's initial one, random search's seed-4 recommendation of the
# 2026-12-24 comparison (548, 0.093, 16, 129, 145, rounded), and that one with slowdown_factor 0.8
# and 0.4; 120 trials a point, seed 11 (every point meets the same placements). Six variants:
#   default            the capture motion of 2026-12-18 (default.yaml: the crouch, the rule at -70)
#   head-after-crouch  task.capture head_delay_s 0.4 (the head goes down once the crouch is done)
#   no-crouch          task.capture crouch false
#   threshold-72       task.capture captured_above_tilt_deg -72
#   no-rolling-robot   the model with no-rolling-robot.patch: ball-robot contacts without rolling
#                      or torsional friction (the ball at condim 3; an explicit ball-carpet pair
#                      keeps the carpet contact's condim 6 and parameters exactly)
#   friction-0.3       friction-0.3.patch: as no-rolling-robot, and the robot's non-foot geoms at
#                      sliding friction 0.3 (so the ball-robot contacts are at 0.3, not 0.6)
# Measured with main at 662b778 (run from the source tree: bash docs/results/capture-motion/run.sh
# GAIT OUT, e.g. configs/gait-learned.yaml runs/capture-motion/learned-gait).
# Since e372828 the defaults are a different capture (no crouch, the rule at -73), so every
# variant names its capture settings in full: default.yaml is the capture of 2026-12-18 (the
# crouch, the rule at -70), and each other variant changes one thing from it.
set -e
cd "$(dirname "$0")/../../.."
GAIT=${1:-configs/gait-learned.yaml}
OUT=${2:-runs/capture-motion/learned-gait}
HERE=docs/results/capture-motion
if [ "$GAIT" = configs/gait-learned.yaml ]; then
  P=(--point "200 0.8 15 110 90" --point "548 0.093 16 129 145" --point "548 0.8 16 129 145" --point "548 0.4 16 129 145")
else
  P=(--point "200 0.8 15 110 90" --point "548 0.093 16 129 145")
fi
L=(--gait "$GAIT" --trials 120 --seed 11 --robots 2 --laylearn build/release/src/cli/laylearn)
# A data folder (models/ and configs/) with one of the patches applied, for LAYLEARN_DATA_DIR.
patched() {
  local d
  d=$(mktemp -d)
  cp -r models configs "$d"/
  (cd "$d" && patch -s -p1) < "$HERE/$1.patch"
  echo "$d"
}
nice python3 scripts/acquisition_landscape.py "$OUT-default" "${L[@]}" --capture "$HERE/default.yaml" "${P[@]}"
for v in head-after-crouch no-crouch threshold-72; do
  nice python3 scripts/acquisition_landscape.py "$OUT-$v" "${L[@]}" --capture "$HERE/$v.yaml" "${P[@]}"
done
for v in no-rolling-robot friction-0.3; do
  LAYLEARN_DATA_DIR=$(patched $v) nice python3 scripts/acquisition_landscape.py "$OUT-$v" "${L[@]}" --capture "$HERE/default.yaml" "${P[@]}"
done
