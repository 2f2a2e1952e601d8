#!/usr/bin/env bash
# The stack of docs/results/reopen/stack.yaml measured as measure.sh measures gait A: each
# acquisition layer's learned policy on its gait, 500 fresh trials (seed 1901), and both gaits'
# speed (30 traversals, seed 2).
#   bash docs/results/reopen/measure-stack.sh STACK_DIR [LAYLEARN]   (from the repository root)
set -euo pipefail
s=$1
L=${2:-build/release/src/cli/laylearn}
d=docs/results/reopen/stack-evaluations
mkdir -p "$d"
eval() {  # NAME GAIT POLICY
  $L acquisition evaluate --gait "$2" --policy "$3" --trials 500 --seed 1901 --robots 2 --json \
    --trials-out "$d/$1-trials.jsonl" > "$d/$1.json"
}
eval sequential-learned "$s/layers/gait/result.yaml" "$s/layers/acquisition/result.yaml"
eval overlapping-learned "$s/layers/acquisition_overlapping/parts/gait.yaml" \
  "$s/layers/acquisition_overlapping/parts/acquisition_overlapping.yaml"
eval sequential-initial "$s/layers/gait/result.yaml" configs/acquisition-initial.yaml
eval overlapping-initial "$s/layers/acquisition_overlapping/parts/gait.yaml" configs/acquisition-initial.yaml
for g in gait:"$s/layers/gait/result.yaml" refined:"$s/layers/acquisition_overlapping/parts/gait.yaml"; do
  $L gait traverse --gait "${g#*:}" --traversals 30 --seed 2 --robots 2 --json \
    > "$d/speed-${g%%:*}.json"
done
