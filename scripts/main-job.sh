#!/usr/bin/env bash
# The main job: install what is missing, build, learn the gait (layer 1) on the simulated ERS-7
# with a demonstration budget (configs/gait-demo.yaml), then time the learned gait against the
# hand-tuned initial gait on fresh traversals. A few minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/build.sh" release
cd "$root"
bin=build/release/src/cli/laylearn
out=${1:-runs/main-job}
if [ -e "$out/result.yaml" ]; then
  echo "main-job: $out already holds a finished run; remove it or name another directory" >&2
  exit 2
fi
if [ -e "$out/checkpoint.json" ]; then
  "$bin" learn configs/gait-demo.yaml --out "$out" --resume
else
  "$bin" learn configs/gait-demo.yaml --out "$out"
fi
echo "timing the initial and the learned gait on 6 fresh traversals each..."
"$bin" gait traverse --gait configs/gait-initial.yaml --traversals 6 --seed 500 --robots 2
"$bin" gait traverse --gait "$out/result.yaml" --traversals 6 --seed 500 --robots 2
echo "the learned gait: $out/result.yaml"
