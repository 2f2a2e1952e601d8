#!/bin/bash
# Two builds of the program give the same outputs (issue 23's rule for a change that must not
# change behaviour): the same commands run with BEFORE and AFTER, every file they write compared
# byte for byte, except what is not a result:
#   timings.jsonl, evaluation-timings.jsonl and the checkpoints (wall-clock seconds, and the
#   digests of those logs), live pages, progress logs and raw trace folders;
#   trials.jsonl and evaluations.jsonl are compared sorted (their lines are in the order the
#   robots finished, which depends on the machine);
#   the output folder's own path, which the files name, is replaced by OUT.
# Usage: tests/same_outputs.sh BEFORE_BINARY AFTER_BINARY [WORK_DIR]
#   e.g. tests/same_outputs.sh /tmp/laylearn-c0ddd42 build/release/src/cli/laylearn
# Runs, with 2 robots each: reproduce --quick (a few minutes on 2 cores), a compare of two
# learners on the quadratic, the overlapping quadratic stack and its report, an acquisition
# evaluate of 24 trials and a gait traverse of 6. Exit status 0 when every file matches, 1 with
# the differing files listed otherwise.
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,16p' "$0" >&2
  exit 2
fi
before=$(realpath "$1")
after=$(realpath "$2")
source_dir=$(cd "$(dirname "$0")/.." && pwd)
work=${3:-$(mktemp -d)}
mkdir -p "$work"
export LAYLEARN_DATA_DIR=$source_dir
configs=$source_dir/configs

run_all() {  # BINARY OUT_DIR
  local bin=$1 out=$2
  mkdir -p "$out"
  "$bin" reproduce --quick --out "$out/reproduce" --robots 2 > "$out/reproduce.out" 2>/dev/null
  "$bin" compare "$configs/quadratic.yaml" --learners policy_gradient,random_search --seeds 2 \
    --budget-trials 300 --robots 2 --out "$out/compare" > "$out/compare.out" 2>/dev/null
  "$bin" run "$configs/overlapping-quadratic.yaml" --out "$out/stack" --seed 3 --robots 2 \
    > "$out/stack.out" 2>/dev/null
  "$bin" report "$out/stack" > "$out/report.out" 2>/dev/null
  "$bin" acquisition evaluate --gait "$configs/gait-learned.yaml" --trials 24 --seed 5 \
    --robots 2 --json > "$out/acquisition.json" 2>/dev/null
  "$bin" gait traverse --gait "$configs/gait-learned.yaml" --traversals 6 --seed 3 --robots 2 \
    --json > "$out/traverse.json" 2>/dev/null
}

echo "before: $before -> $work/before" >&2
run_all "$before" "$work/before"
echo "after:  $after -> $work/after" >&2
run_all "$after" "$work/after"

normalised() {  # SIDE FILE: the file with its side's folder named OUT, sorted if its lines are unordered
  local side=$1 file=$2
  case "$file" in
    *trials.jsonl | *evaluations.jsonl) sed "s#$work/$side#OUT#g" "$work/$side/$file" | sort ;;
    *) sed "s#$work/$side#OUT#g" "$work/$side/$file" ;;
  esac
}

status=0
compared=0
while IFS= read -r f; do
  if [ ! -f "$work/after/$f" ]; then
    echo "only before: $f"
    status=1
    continue
  fi
  compared=$((compared + 1))
  if ! cmp -s <(normalised before "$f") <(normalised after "$f"); then
    echo "differs: $f"
    status=1
  fi
done < <(cd "$work/before" && find . -type f ! -name '*timings.jsonl' ! -name 'checkpoint.json*' \
  ! -name live.html ! -path '*/traces/*' ! -name '*.log' | sort)
while IFS= read -r f; do
  [ -f "$work/before/$f" ] || { echo "only after: $f"; status=1; }
done < <(cd "$work/after" && find . -type f ! -name '*timings.jsonl' ! -name 'checkpoint.json*' \
  ! -name live.html ! -path '*/traces/*' ! -name '*.log' | sort)
echo "$compared files compared: $([ $status = 0 ] && echo 'all the same' || echo 'see above')" >&2
exit $status
