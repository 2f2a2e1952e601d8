#!/usr/bin/env bash
# The measurements of docs/results/reopen.md: gait A's acquisition learned with and without the
# gait's body heights re-opened, each learned policy and the initial one on 500 fresh trials
# (seed 1901, the posture table's placements), and both gaits' speed (30 traversals, seed 2).
#   bash docs/results/reopen/measure.sh [LAYLEARN]      (from the repository root)
set -euo pipefail
L=${1:-build/release/src/cli/laylearn}
d=docs/results/reopen
r=docs/results/reproduction-2026-12-18/layers  # the run it was measured against (its gait_A is the present run's too)
eval() {  # NAME GAIT [POLICY]
  local name=$1 gait=$2 policy=${3:-}
  $L acquisition evaluate --gait "$gait" ${policy:+--policy "$policy"} --trials 500 --seed 1901 \
    --robots 2 --json --trials-out "$d/evaluations/$name-trials.jsonl" > "$d/evaluations/$name.json"
}
mkdir -p "$d/evaluations"
eval reopened-learned "$d/refined-gait-A.yaml" "$d/learned-acquisition-A.yaml"
eval reopened-initial "$d/refined-gait-A.yaml"
eval sequential-learned "$r/gait_A/result.yaml" "$r/acquisition_A/result.yaml"
eval sequential-initial "$r/gait_A/result.yaml"
for g in refined:"$d/refined-gait-A.yaml" A:"$r/gait_A/result.yaml"; do
  $L gait traverse --gait "${g#*:}" --traversals 30 --seed 2 --robots 2 --json \
    > "$d/evaluations/speed-${g%%:*}.json"
done
