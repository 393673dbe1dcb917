#!/usr/bin/env bash
# The disc pressed straight into the cut's block (tbm cut --indent), S 80 / p 6, the
# 17-inch disc, one packing (seed 1): what the rock under the tip bears without the
# pass. At the paper preset (2.7 mm spheres) the elastic-brittle granite-paper and the
# parallel-bond granite at 0.1 m/s, and granite-paper on graded blocks with 1.5 and
# 1 mm spheres in the cutting band (p/d 2 and 3); on the coarse preset (4 mm) granite-coarse and the
# parallel-bond granite with and without rolling resistance at 0.05 m/s. A finished run
# (runs/NAME/indentation.json) is not run again.
#
#   bash run.sh          make the missing runs, then the table
#   bash run.sh table    the table only
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../../.." && pwd)"
tbm="${TBM:-$root/build/bin/tbm}"
mat="$here/../materials"
runs=(
  "paper-granite-paper|--material granite-paper --indent-speed-m-s 0.1"
  "paper-granite-pb-2.7|--material $mat/granite-pb-2.7.toml --indent-speed-m-s 0.1"
  "paper-granite-paper-graded-1.5|--material granite-paper --graded --fine-radius-mm 1.5 --indent-speed-m-s 0.1"
  "paper-granite-paper-graded-1|--material granite-paper --graded --fine-radius-mm 1 --indent-speed-m-s 0.1"
  "coarse-granite-coarse|--preset coarse --material granite-coarse"
  "coarse-granite-pb|--preset coarse --material $mat/granite-pb-2.7.toml"
  "coarse-granite-pb-rolling|--preset coarse --material $mat/granite-pb-2.7-rolling.toml"
)
if [ "${1:-}" != table ]; then
  for entry in "${runs[@]}"; do
    dir="$here/runs/${entry%%|*}"
    [ -f "$dir/indentation.json" ] && continue
    # shellcheck disable=SC2086
    "$tbm" cut --indent --spacing-mm 80 --penetration-mm 6 --threads 1 ${entry#*|} --out "$dir" > /dev/null
  done
fi
python3 - "$here" <<'PY'
import csv, json, os, sys
here = sys.argv[1]
print("| run | spheres | peak kN (at depth mm) | force at p kN | mean pressure at p MPa | contacts at p | bonds broken (outside the band) | CPU s |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for name in sorted(os.listdir(os.path.join(here, "runs"))):
    d = os.path.join(here, "runs", name)
    j = json.load(open(os.path.join(d, "indentation.json")))
    rows = list(csv.DictReader(open(os.path.join(d, "indentation.csv"))))
    peak = max(rows, key=lambda r: float(r["force_kN"]))
    print(f"| {name} | {j['particles']:,} | {float(peak['force_kN']):.0f} ({float(peak['depth_mm']):.1f}) | {j['force_at_depth_kN']:.1f} "
          f"| {j['mean_pressure_MPa']:.1f} | {j['contacts_at_depth']} | {j['broken_bonds']:,} ({j['broken_bonds_outside_band']:,}) | {j['cpu_seconds']:.0f} |")
PY
