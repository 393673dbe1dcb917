#!/usr/bin/env bash
# Engine benchmark table: tbm bench at several sizes and thread counts.
# Usage: tests/benchmarks/engine_scaling.sh [STEPS] [SIZES...]
# Packings are generated once per size (tbm bench --write-packing) and reused, so
# the timings compare the same spheres at 1 and 2 threads. Prints one line per run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
steps=${1:-1000}
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10000 30000 100000 300000)
tbm=build/bin/tbm
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "%-9s %-7s %-10s %-10s %-12s %-12s %-9s %-9s %-10s %s\n" particles threads pairs seconds \
  pair_steps/s particle_st/s ns/pair B/particle rss_MB state_hash
for n in "${sizes[@]}"; do
  "$tbm" bench --particles "$n" --steps 1 --warmup 0 --threads 2 --write-packing "$work/p$n.txt" > /dev/null
  for t in 1 2; do
    "$tbm" bench --packing "$work/p$n.txt" --steps "$steps" --warmup 100 --threads "$t" --json > "$work/r.json"
    python3 - "$work/r.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{j['particles']:<9} {j['threads']:<7} {j['pairs']:<10.0f} {j['seconds']:<10.3f} {j['pair_steps_per_s']:<12.4g} "
      f"{j['particle_steps_per_s']:<12.4g} {j['ns_per_pair_step']:<9.2f} {j['bytes_per_particle']:<9.0f} "
      f"{j['peak_rss_bytes']/1e6:<10.0f} {j['state_hash']}")
print("   stages (s):", ", ".join(f"{k} {v:.3f}" for k, v in j['stage_seconds'].items()),
      f"| rebuilds {j['rebuilds']}, broken {j['broken_bonds']}", file=sys.stderr)
PY
  done
done
