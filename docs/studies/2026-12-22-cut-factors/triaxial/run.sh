#!/usr/bin/env bash
# Triaxial check of the cut's rocks at the radius they cut with (2.7 mm): the
# unconfined and the 10 MPa-confined peak of a 10-diameter square prism, three packing
# seeds, and the Mohr-Coulomb friction angle through both. One JSON per material and
# seed (a finished one is not run again); `bash run.sh table` prints the means.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../../.." && pwd)"
tbm="${TBM:-$root/build/bin/tbm}"
mat="$here/../materials"
materials=(granite-paper "$mat/granite-pb-2.7.toml" "$mat/granite-pb-2.7-rolling.toml")
if [ "${1:-}" != table ]; then
  for m in "${materials[@]}"; do
    for seed in 1 2 3; do
      out="$here/$(basename "$m" .toml)-seed$seed.json"
      [ -f "$out" ] && continue
      "$tbm" lab triaxial --material "$m" --confining-mpa 10 --seed "$seed" --threads 1 --json > "$out.partial"
      mv "$out.partial" "$out"
    done
  done
fi
python3 - "$here" <<'PY'
import glob, json, os, statistics, sys
rows = {}
for f in sorted(glob.glob(os.path.join(sys.argv[1], "*-seed*.json"))):
    j = json.load(open(f))
    rows.setdefault(j["material"], []).append(j)
print("| material | unconfined peak MPa | confined peak (10 MPa) MPa | friction angle deg | cohesion MPa | seeds |")
print("|---|---:|---:|---:|---:|---:|")
for name, js in rows.items():
    def m(key):
        v = [j[key] for j in js]
        return f"{statistics.mean(v):.1f} ± {statistics.stdev(v):.1f}" if len(v) > 1 else f"{v[0]:.1f}"
    print(f"| {name} | {m('unconfined_peak_MPa')} | {m('confined_peak_MPa')} | {m('friction_angle_deg')} | {m('cohesion_MPa')} | {len(js)} |")
PY
