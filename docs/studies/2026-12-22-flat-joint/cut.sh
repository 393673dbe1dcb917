#!/usr/bin/env bash
# The flat-joint granite in the cut-factor screen's scene (docs/studies/2026-12-22-cut-factors):
# the unrelieved pass alone, 30 mm steady, 0.6 m/s, 0.8 dt_crit, seed 1, one thread, at
# S 80 mm and p 6 or 10 mm, beside the shipped elastic-brittle granite-paper.
#   bash cut.sh run [WORKERS]   make every missing run (resumable: checkpoints every 5 min)
#   bash cut.sh table           print the table of the finished runs
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
tbm="${TBM:-$root/build/bin/tbm}"
common=(--spacing-mm 80 --preset paper --speed-m-s 0.6 --steady-mm 30 --single-pass
        --time-step-safety 0.8 --seed 1 --threads 1 --checkpoint-minutes 5 --json)
# name | penetration mm | material
runs=(
  "fj-p6|6|$here/granite-paper-flat-joint.toml"
  "fj-p10|10|$here/granite-paper-flat-joint.toml"
  "ep-p10|10|granite-paper"
)
run_one() {
  local dir="$here/cuts/$1"
  [ -f "$dir/summary.json" ] && return 0
  mkdir -p "$dir"
  "$tbm" cut "${common[@]}" --penetration-mm "$2" --material "$3" --out "$dir" --resume > "$dir/stdout.json" 2> "$dir/stderr.txt" ||
    echo "run $1 failed: see $dir/stderr.txt" >&2
}
worker() {
  for entry in "${runs[@]}"; do
    IFS='|' read -r name p material <<< "$entry"
    mkdir -p "$here/cuts"
    exec 9> "$here/cuts/$name.lock"
    flock -n 9 || continue
    run_one "$name" "$p" "$material"
    flock -u 9
  done
}
table() {
  echo "| run | F_N kN | F_R kN | CSM F_N / F_R kN | DEM − CSM F_N | broken | CPU s |"
  echo "|---|---:|---:|---:|---:|---:|---:|"
  for entry in "${runs[@]}"; do
    IFS='|' read -r name p material <<< "$entry"
    local s="$here/cuts/$name/summary.json"
    [ -f "$s" ] || { echo "| $name | (not run) | | | | | |"; continue; }
    python3 - "$name" "$s" <<'PY'
import json, sys
name, path = sys.argv[1:3]
s = json.load(open(path))
fn, fr = s["normal_kN"], s["rolling_kN"]
c = s["cfm"]
print(f"| {name} | {fn:.2f} | {fr:.2f} | {c['normal_kN']:.1f} / {c['rolling_kN']:.1f} | {100*(fn/c['normal_kN']-1):+.1f} % | "
      f"{s['broken_bonds_tension']+s['broken_bonds_shear']} | {s['cpu_seconds']:.0f} |")
PY
  done
}
case "${1:-}" in
  run) for ((w = 0; w < ${2:-1}; ++w)); do worker & done; wait ;;
  table) table ;;
  *) echo "usage: bash cut.sh run [WORKERS] | table" >&2; exit 2 ;;
esac
