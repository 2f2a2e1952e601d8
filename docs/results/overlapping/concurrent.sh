#!/usr/bin/env bash
# The concurrent runs of docs/results/overlapping.md: concurrent.yaml, seeds 1-3 (three, not five:
# what the session's time allowed), each learned policy measured as run.sh measures the others
# (500 fresh trials, seed 1901, on the gait it refined; that gait's speed on 30 traversals, seed 2).
#   nice bash docs/results/overlapping/concurrent.sh OUT [LAYLEARN]     (from the repository root)
set -euo pipefail
out=$1
L=${2:-build/release/src/cli/laylearn}
d=docs/results/overlapping
mkdir -p "$out/evaluations"
for s in 1 2 3; do
  r="$out/concurrent-$s"
  if [ ! -s "$r/result.yaml" ]; then
    if [ -d "$r" ]; then $L learn "$d/concurrent.yaml" --out "$r" --seed "$s" --resume
    else $L learn "$d/concurrent.yaml" --out "$r" --seed "$s"; fi
  fi
  e="$out/evaluations/concurrent-$s"
  if [ ! -s "$e.json" ]; then
    $L acquisition evaluate --gait "$r/parts/gait.yaml" --policy "$r/parts/own.yaml" --trials 500 \
      --seed 1901 --robots 2 --json --trials-out "$e-trials.jsonl" > "$e.json.part"
    mv "$e.json.part" "$e.json"
  fi
  if [ ! -s "$out/evaluations/speed-concurrent-$s.json" ]; then
    $L gait traverse --gait "$r/parts/gait.yaml" --traversals 30 --seed 2 --robots 2 --json \
      > "$out/evaluations/speed-concurrent-$s.json.part"
    mv "$out/evaluations/speed-concurrent-$s.json.part" "$out/evaluations/speed-concurrent-$s.json"
  fi
done
