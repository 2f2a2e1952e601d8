#!/bin/bash
# Both comparisons' random-search recommendations (sensor reward: docs/results/learners-acquisition-2026-12-24,
# under-chin reward: docs/results/learners-acquisition-under-chin-2026-12-24), each on 100 fresh trials, seed 31, on
# configs/gait-learned.yaml with the sensor reward: successes (the sensor's) and
# captures_under_chin side by side. Program: main at 6eb8334. OUT: where the policies and results go.
set -e
cd "$(dirname "$0")/../../../.."
OUT=${1:-runs/recommendations-seed-31}  # relative to the source tree
mkdir -p "$OUT"
for src in sensor:docs/results/learners-acquisition-2026-12-24 under_chin:docs/results/learners-acquisition-under-chin-2026-12-24; do
  name=${src%%:*}; dir=${src#*:}
  for k in 1 2 3 4 5; do
    python3 - "$dir/runs/random_search/seed-$k/result.yaml" > $OUT/$name-$k.yaml <<'PY'
import sys, yaml
r = yaml.safe_load(open(sys.argv[1]))
print("policy:")
for k, v in r["policy"].items(): print(f"  {k}: {v!r}")
PY
    nice build/release/src/cli/laylearn acquisition evaluate --policy $OUT/$name-$k.yaml \
      --gait configs/gait-learned.yaml --trials 100 --seed 31 --robots 2 --json > $OUT/$name-$k.json
  done
done
