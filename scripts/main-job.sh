#!/usr/bin/env bash
# The main job: install what is missing, build, and reproduce the paper's results section with
# demonstration budgets (`laylearn reproduce --quick`, configs/reproduce-quick.yaml): gaits A, B
# and C learned from the hand-tuned gait on the simulated ERS-7, ball acquisition learned on each,
# Tables III and IV, Fig. 5, the plots and a replay page. Under 10 minutes on 2 cores; it ends by
# naming the report. An interrupted job continues where it stopped when run again.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/build.sh" release
cd "$root"
bin=build/release/src/cli/laylearn
out=${1:-runs/main-job}
if [ -e "$out/report.md" ]; then
  echo "main-job: $out already holds a finished reproduction ($out/report.md); remove it or name another directory" >&2
  exit 2
fi
if [ -e "$out/manifest.json" ]; then
  "$bin" reproduce --quick --out "$out" --robots 2 --resume
else
  "$bin" reproduce --quick --out "$out" --robots 2
fi
