#!/usr/bin/env bash
# A quick screen on the coarse preset (4 mm spheres, 5 m/s = 2 v*, so forces read high;
# one packing each): the unrelieved pass at S 80, p 6 of the parallel-bond granite
# (granite-coarse-parallel-bond) and of the elastic-brittle granite-coarse, with the
# block's depth below the cut and its side margins grown, sleeping off, local damping
# off, a 2 mm graded band. A finished run (runs/NAME/summary.json) is not run again.
#
#   bash run.sh          make the missing runs, one after the other, then the table
#   bash run.sh table    the table only
#   python3 cracks.py runs/pb/cracks.vtp   where and when the bonds broke
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../../.." && pwd)"
tbm="${TBM:-$root/build/bin/tbm}"
pb=(--material granite-coarse-parallel-bond)
big=(--depth-margin-mm 135 --side-margin-mm 240)
runs=(
  "pb|${pb[*]} --vtk-every-mm 30"
  "pb-no-sleep|${pb[*]} --no-sleep"
  "pb-deep|${pb[*]} --depth-margin-mm 135"
  "pb-wide|${pb[*]} --side-margin-mm 240"
  "pb-deep-wide|${pb[*]} ${big[*]}"
  "pb-deeper-wide|${pb[*]} --depth-margin-mm 225 --side-margin-mm 240 --vtk-every-mm 60"
  "pb-deep-wide-no-local-damping|${pb[*]} ${big[*]} --local-damping 0"
  "pb-deep-wide-graded-2mm|${pb[*]} ${big[*]} --graded --fine-radius-mm 2"
  "eb|--material granite-coarse"
  "eb-deep|--material granite-coarse --depth-margin-mm 135"
)
if [ "${1:-}" != table ]; then
  for entry in "${runs[@]}"; do
    name="${entry%%|*}" flags="${entry#*|}" dir="$here/runs/${entry%%|*}"
    [ -f "$dir/summary.json" ] && continue
    # shellcheck disable=SC2086
    "$tbm" cut --preset coarse --spacing-mm 80 --penetration-mm 6 --single-pass --threads 1 $flags --out "$dir" --json > /dev/null
    last=$(ls "$dir"/vtk/cracks_*.vtp 2>/dev/null | tail -1 || true)
    if [ -n "$last" ]; then cp "$last" "$dir/cracks.vtp"; rm -r "$dir/vtk"; fi
  done
fi
python3 - "$here" <<'PY'
import json, os, sys
here = sys.argv[1]
print("| run | F_N kN | F_R kN | bonds broken (outside the band) of all | ejected | spheres | block depth mm | CPU s |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for name in sorted(os.listdir(os.path.join(here, "runs"))):
    j = json.load(open(os.path.join(here, "runs", name, "summary.json")))
    print(f"| {name} | {j['normal_kN']:.1f} | {j['rolling_kN']:.1f} | {j['broken_bonds']:,} ({j['broken_bonds_outside_band']:,}) of {j['bonds']:,} "
          f"| {j['ejected_particles']} | {j['particles']:,} | {j['block_mm'][2]:.0f} | {j['cpu_seconds']:.0f} |")
PY
