#!/usr/bin/env bash
# The refinement runs of docs/results/overlapping.md, after run.sh: for each seed, gait A's body
# heights re-optimised in the acquisition task holding that seed's sequential acquisition policy
# (refine.yaml), then the held policy on the refined gait measured on run.sh's 500 fresh trials
# (seed 1901) and the refined gait's speed on its 30 traversals (seed 2).
#   nice bash docs/results/overlapping/refine.sh OUT [LAYLEARN]     (from the repository root)
set -euo pipefail
out=$(realpath "$1")
L=${2:-build/release/src/cli/laylearn}
d=docs/results/overlapping
root=$(pwd)
for s in 1 2 3 4 5; do
  cfg="$out/refine-$s.yaml"
  sed -e "s#HOLD#$out/seq-$s/result.yaml#" \
      -e "s#\.\./\.\./\.\./configs/#$root/configs/#" \
      -e "s#\.\./reproduction/#$root/docs/results/reproduction/#" "$d/refine.yaml" > "$cfg"
  if [ ! -s "$out/refine-$s/result.yaml" ]; then
    if [ -d "$out/refine-$s" ]; then $L learn "$cfg" --out "$out/refine-$s" --seed "$s" --resume
    else $L learn "$cfg" --out "$out/refine-$s" --seed "$s"; fi
  fi
  e="$out/evaluations/refine-$s"
  if [ ! -s "$e.json" ]; then
    $L acquisition evaluate --gait "$out/refine-$s/parts/gait.yaml" --policy "$out/refine-$s/parts/own.yaml" \
      --trials 500 --seed 1901 --robots 2 --json --trials-out "$e-trials.jsonl" > "$e.json.part"
    mv "$e.json.part" "$e.json"
  fi
  if [ ! -s "$out/evaluations/speed-refine-$s.json" ]; then
    $L gait traverse --gait "$out/refine-$s/parts/gait.yaml" --traversals 30 --seed 2 --robots 2 --json \
      > "$out/evaluations/speed-refine-$s.json.part"
    mv "$out/evaluations/speed-refine-$s.json.part" "$out/evaluations/speed-refine-$s.json"
  fi
done
