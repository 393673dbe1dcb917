#!/usr/bin/env bash
# Every shipped material's cutting block left alone for the time of a paper-preset cut
# (S 80 mm, p 6 mm, both passes' duration), without local damping, sleeping as the cut
# sleeps: tbm cut --at-rest. One JSON per material here.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
tbm="${TBM:-$here/../../../../build/bin/tbm}"
for m in granite-initial granite-paper granite-fine granite-coarse granite-coarse-parallel-bond; do
  "$tbm" cut --at-rest --preset paper --spacing-mm 80 --penetration-mm 6 --material "$m" --local-damping 0 \
    --threads 1 --json > "$here/$m.json"
done
