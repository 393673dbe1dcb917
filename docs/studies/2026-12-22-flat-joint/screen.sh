#!/bin/bash
# Flat-joint screening on the coarse granite specimens (4 mm spheres, 10 across, seed 1):
# UCS, E, nu and BTS of one packing for each row of points.txt (overrides of base.toml).
# Resumable: a point already in screen.csv is skipped. Run from the repository root:
#   nice -n 19 bash docs/studies/2026-12-22-flat-joint/screen.sh [threads]
set -euo pipefail
here=docs/studies/2026-12-22-flat-joint
threads=${1:-1}
out=$here/screen.csv
[ -f "$out" ] || echo "point,overrides,ucs_MPa,bts_MPa,ucs_to_bts,youngs_modulus_GPa,poisson_ratio,ucs_elements_broken_at_peak,wall_s" > "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
while IFS='|' read -r point overrides; do
  [[ -z "$point" || "$point" == \#* ]] && continue
  grep -q "^$point," "$out" && continue
  cp $here/base.toml "$work/$point.toml"
  sed -i "s/^name = .*/name = \"$point\"/" "$work/$point.toml"
  for kv in $overrides; do
    k=${kv%%=*}; v=${kv#*=}
    if grep -q "^$k = " "$work/$point.toml"; then sed -i "s/^$k = .*/$k = $v/" "$work/$point.toml"; else echo "$k = $v" >> "$work/$point.toml"; fi
  done
  u=$(build/bin/tbm lab ucs --material "$work/$point.toml" --threads "$threads" --json)
  b=$(build/bin/tbm lab brazilian --material "$work/$point.toml" --threads "$threads" --json)
  python3 - "$point" "$overrides" "$u" "$b" >> "$out" <<'PY'
import json, sys
point, overrides, u, b = sys.argv[1:5]
u, b = json.loads(u), json.loads(b)
peak = u.get("damage_at_peak", {})
broken = peak.get("joint elements broken in tension", 0) + peak.get("joint elements broken in shear", 0)
print(f"{point},{overrides},{u['ucs_MPa']:.2f},{b['bts_MPa']:.3f},{u['ucs_MPa']/b['bts_MPa']:.2f},"
      f"{u['youngs_modulus_GPa']:.2f},{u['poisson_ratio']:.3f},{broken},{u['wall_seconds']+b['wall_seconds']:.0f}")
PY
  tail -1 "$out"
done < $here/points.txt
