#!/usr/bin/env bash
# Cost of the flat joint against the parallel bond on the same UCS specimen (4 mm spheres,
# 10 across, seed 1, bond range 1.5 both): wall time of the UCS test on one thread, its
# steps and time step, and bonded-pair steps per second. Run on an otherwise idle machine:
#   bash docs/studies/2026-12-22-flat-joint/cost.sh > docs/studies/2026-12-22-flat-joint/cost.csv
set -euo pipefail
tbm=${TBM:-build/bin/tbm}
echo "material,law,particles,bonds,steps,time_step_s,wall_s,bond_steps_per_s"
for m in granite-coarse-parallel-bond granite-coarse-flat-joint; do
  "$tbm" lab ucs --material "$m" --threads 1 --json | python3 -c "
import json, sys
j = json.load(sys.stdin)
law = 'flat-joint' if 'flat-joint' in '$m' else 'parallel-bond'
print(f\"$m,{law},{j['particles']},{j['bonds']},{j['steps']},{j['time_step_s']:.4g},{j['wall_seconds']:.1f},{j['steps']*j['bonds']/j['wall_seconds']:.3g}\")"
done
