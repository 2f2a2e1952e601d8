#!/usr/bin/env bash
# The measurements of docs/results/overlapping.md: ball acquisition on the reproduction's gait A,
# learned sequentially (sequential.yaml) and with the gait's body heights re-opened (reopen.yaml),
# seeds 1-5 each, the same budget (1060 trials a run). Every learned policy is measured on the same
# 500 fresh trials (seed 1901, the posture table's placements), each on the gait it walks on
# (gait A, or the refined gait the re-opening run wrote); each refined gait's speed is measured on
# 30 timed traversals (seed 2), as gait A's own.
#   nice bash docs/results/overlapping/run.sh OUT [LAYLEARN]     (from the repository root)
set -euo pipefail
out=$1
L=${2:-build/release/src/cli/laylearn}
d=docs/results/overlapping
gaitA=docs/results/reproduction/layers/gait_A/result.yaml
mkdir -p "$out/evaluations"
evaluate() {  # NAME GAIT [POLICY]
  local name=$1 gait=$2 policy=${3:-}
  [ -s "$out/evaluations/$name.json" ] && return
  $L acquisition evaluate --gait "$gait" ${policy:+--policy "$policy"} --trials 500 --seed 1901 \
    --robots 2 --json --trials-out "$out/evaluations/$name-trials.jsonl" > "$out/evaluations/$name.json.part"
  mv "$out/evaluations/$name.json.part" "$out/evaluations/$name.json"
}
speed() {  # NAME GAIT
  [ -s "$out/evaluations/speed-$1.json" ] && return
  $L gait traverse --gait "$2" --traversals 30 --seed 2 --robots 2 --json > "$out/evaluations/speed-$1.json.part"
  mv "$out/evaluations/speed-$1.json.part" "$out/evaluations/speed-$1.json"
}
learn() {  # CONFIG RUN SEED
  if [ -s "$out/$2/result.yaml" ]; then return; fi
  if [ -d "$out/$2" ]; then $L learn "$d/$1.yaml" --out "$out/$2" --seed "$3" --resume
  else $L learn "$d/$1.yaml" --out "$out/$2" --seed "$3"; fi
}
evaluate initial "$gaitA"
speed A "$gaitA"
# Seed 1 of the sequential stack is the reproduction's own acquisition_A layer: it runs last, as a
# check that it reproduces docs/results/reproduction/layers/acquisition_A/result.yaml.
for s in 1 2 3 4 5; do
  learn reopen "reopen-$s" "$s"
  evaluate "reopen-$s" "$out/reopen-$s/parts/gait.yaml" "$out/reopen-$s/parts/own.yaml"
  speed "reopen-$s" "$out/reopen-$s/parts/gait.yaml"
  if [ "$s" != 1 ]; then
    learn sequential "seq-$s" "$s"
    evaluate "seq-$s" "$gaitA" "$out/seq-$s/result.yaml"
  fi
done
learn sequential seq-1 1
evaluate seq-1 "$gaitA" "$out/seq-1/result.yaml"
