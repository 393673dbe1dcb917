#!/usr/bin/env bash
# The cut's factors one at a time, then together: what moves the DEM cut's forces
# towards the CSM model's (S 80 mm, p 6 mm, 17-inch disc, granite of Table 1).
#
# Screening scene: the unrelieved pass alone (--single-pass), 30 mm steady part, the
# `paper` preset's 0.8 dt_crit, every run at 0.6 m/s (0.26-0.29 v* of these rocks),
# packing seed 1. Each run is `tbm cut ... --out runs/NAME`; a finished run
# (runs/NAME/summary.json) is never run again, a killed one resumes from its checkpoint.
#
#   bash run.sh run [WORKERS]   make every missing run (WORKERS at once, one thread each; default 1)
#   bash run.sh table           the table of the finished runs (table.md)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
tbm="${TBM:-$root/build/bin/tbm}"
mat="$here/materials"
common=(--spacing-mm 80 --penetration-mm 6 --preset paper --speed-m-s 0.6 --steady-mm 30 --single-pass
        --time-step-safety 0.8 --seed 1 --threads 1 --checkpoint-minutes 5 --json)

# name | what it changes | material | extra flags
runs=(
  "A-today|the shipped cut: elastic-brittle granite-paper (UCS 71 MPa), 2.7 mm, local damping 0.7, spin v/R|granite-paper|"
  "B-no-local-damping|A without local damping (contact damping 0.05 only)|granite-paper|--local-damping 0"
  "D-parallel-bond|A on the parallel-bond granite (UCS 131 MPa in the lab)|$mat/granite-pb-2.7.toml|"
  "E-pb-no-local-damping|D without local damping|$mat/granite-pb-2.7.toml|--local-damping 0"
  "F-pb-rolling|E with rolling resistance 0.3 on unbonded contacts|$mat/granite-pb-2.7-rolling.toml|--local-damping 0"
  "L-contact-damping|B with contact damping 0.3 (restitution 0.37, from 0.85)|$mat/granite-paper-damped.toml|--local-damping 0"
  "C-free-disc|A with the disc turning on its bearing|granite-paper|--free-disc"
  "K-no-sleep|A with every sphere integrated every step (sleeping off)|granite-paper|--no-sleep"
  "G-graded|A on a graded block: 1.5 mm spheres in the band (p/d 2), 2.7 mm outside|granite-paper|--graded --fine-radius-mm 1.5"
  "O-pb-graded-big-block|D on a graded block (1.5 mm band, 4 mm far field) 135 mm deep below the cut, 240 mm beside the grooves|$mat/granite-pb-2.7.toml|--graded --fine-radius-mm 1.5 --coarse-radius-mm 4 --depth-margin-mm 135 --side-margin-mm 240"
  "I-deeper-block|A with 90 mm of rock below the cut (default 45)|granite-paper|--depth-margin-mm 90"
  "J-wider-block|A with 160 mm of rock beside each groove (default 80)|granite-paper|--side-margin-mm 160"
  "N-pb-no-sleep|D with every sphere integrated every step (sleeping off)|$mat/granite-pb-2.7.toml|--no-sleep"
  "M-pb-rolling-damped|F with contact damping 0.3|$mat/granite-pb-2.7-rolling-damped.toml|--local-damping 0"
  "H-together|F, free disc, graded 1.5 mm band|$mat/granite-pb-2.7-rolling.toml|--local-damping 0 --free-disc --graded --fine-radius-mm 1.5"
)

run_one() {
  local name="$1" material="$2" extra="$3" dir="$here/runs/$1"
  [ -f "$dir/summary.json" ] && return 0
  mkdir -p "$dir"
  # shellcheck disable=SC2086
  "$tbm" cut "${common[@]}" --material "$material" $extra --out "$dir" --resume > "$dir/stdout.json" 2> "$dir/stderr.txt" ||
    echo "run $name failed: see $dir/stderr.txt" >&2
}

worker() {
  for entry in "${runs[@]}"; do
    IFS='|' read -r name what material extra <<< "$entry"
    mkdir -p "$here/runs"
    exec 9> "$here/runs/$name.lock"
    flock -n 9 || continue  # another worker has it
    run_one "$name" "$material" "$extra"
    flock -u 9
  done
}

# One number from a tbm cut summary: the top-level key (2 spaces deep), e.g. normal_kN.
value() { awk -v k="\"$2\":" '$1 == k && substr($0, 1, 3) == "  \"" { gsub(/,$/, "", $2); print $2; exit }' "$1"; }

table() {
  {
    echo "| run | what it changes | F_N kN | F_R kN | F_R/F_N | CSM F_N / F_R kN | broken | outside band | ejected | spheres | CPU s |"
    echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    for entry in "${runs[@]}"; do
      IFS='|' read -r name what material extra <<< "$entry"
      local s="$here/runs/$name/summary.json"
      if [ ! -f "$s" ]; then echo "| $name | $what | (not run) | | | | | | | | |"; continue; fi
      local fn fr csm_fn csm_fr
      fn=$(value "$s" normal_kN); fr=$(value "$s" rolling_kN)
      csm_fn=$(awk '/"cfm": \{/ {c=1} c && /"normal_kN":/ {gsub(/,$/, "", $2); print $2; exit}' "$s")
      csm_fr=$(awk '/"cfm": \{/ {c=1} c && /"rolling_kN":/ {gsub(/,$/, "", $2); print $2; exit}' "$s")
      printf '| %s | %s | %.2f | %.2f | %.3f | %.1f / %.1f | %s | %s | %s | %s | %.0f |\n' "$name" "$what" "$fn" "$fr" \
        "$(awk -v a="$fr" -v b="$fn" 'BEGIN { print (b > 0 ? a / b : 0) }')" "$csm_fn" "$csm_fr" \
        "$(( $(value "$s" broken_bonds_tension) + $(value "$s" broken_bonds_shear) ))" \
        "$(value "$s" broken_bonds_outside_band)" "$(value "$s" ejected_particles)" "$(value "$s" particles)" \
        "$(value "$s" cpu_seconds)"
    done
  } > "$here/table.md"
  cat "$here/table.md"
}

case "${1:-}" in
  run)
    workers="${2:-1}"
    for ((k = 1; k < workers; ++k)); do worker & done
    worker
    wait
    table
    ;;
  table) table ;;
  *) echo "usage: bash run.sh run [WORKERS] | table" >&2; exit 2 ;;
esac
