#!/usr/bin/env bash
# Long-run determinism: a whole cut at a preset on 1 thread, on 2 threads,
# and (when tbm cut has --checkpoint-minutes/--resume) killed part-way and resumed,
# must give the same bits. Compares summary.json with the timing and thread fields
# removed (nlohmann's JSON writes every double round-trip exactly, so equal text is
# equal bits) and forces.csv byte for byte.
# Usage: tests/benchmarks/long_run_determinism.sh [PRESET] [S_MM] [P_MM]   (default coarse 80 6)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
preset=${1:-coarse}
spacing=${2:-80}
penetration=${3:-6}
tbm=build/bin/tbm
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cut() {  # cut DIR THREADS [extra flags...]
  local dir=$1 threads=$2
  shift 2
  "$tbm" cut --preset "$preset" --spacing-mm "$spacing" --penetration-mm "$penetration" --threads "$threads" \
    --out "$dir" "$@" > /dev/null
}
strip() {  # the summary without wall times and thread counts
  python3 -c '
import json, sys
j = json.load(open(sys.argv[1]))
def clean(o):
    if isinstance(o, dict):
        return {k: clean(v) for k, v in o.items()
                if k not in ("wall_seconds", "packing_seconds", "threads", "forces_file", "resumed", "checkpoints_written")}
    if isinstance(o, list):
        return [clean(v) for v in o]
    return o
print(json.dumps(clean(j), indent=1, sort_keys=True))' "$1"
}
start=$(date +%s)
cut "$work/one" 1
t1=$(( $(date +%s) - start ))
start=$(date +%s)
cut "$work/two" 2
t2=$(( $(date +%s) - start ))
status=0
compare() {  # compare NAME DIR
  if cmp -s "$work/one/forces.csv" "$2/forces.csv" && [ "$(strip "$work/one/summary.json")" == "$(strip "$2/summary.json")" ]; then
    echo "$1: same bits as 1 thread"
  else
    echo "$1: DIFFERENT from 1 thread"; status=1
    diff <(strip "$work/one/summary.json") <(strip "$2/summary.json") | head -20 || true
  fi
}
echo "preset $preset, S $spacing mm, p $penetration mm: 1 thread ${t1} s, 2 threads ${t2} s (wall, with packing)"
compare "2 threads" "$work/two"
if "$tbm" cut --help | grep -q -- '--resume'; then
  # Kill the run half-way through (by wall time), then resume from its checkpoint.
  half=$(( (t2 + 1) / 2 ))
  timeout -s KILL "$half" "$tbm" cut --preset "$preset" --spacing-mm "$spacing" --penetration-mm "$penetration" \
    --threads 2 --out "$work/resumed" --checkpoint-minutes 0.05 > /dev/null 2>&1 || true
  cut "$work/resumed" 2 --checkpoint-minutes 0.05 --resume
  compare "2 threads killed after ${half} s and resumed" "$work/resumed"
else
  echo "tbm cut has no --resume yet: the resumed run is covered by stability_cut_tests (CuttingExtremes.OneThreadTwoThreadsAndResumedCutsGiveTheSameBits)"
fi
exit $status
