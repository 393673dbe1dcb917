#!/bin/bash
# The `paper` preset's own check: the two settings the paper-case fidelity table
# allows one at a time — a 60 mm steady part (its run 15) and half the default margins (run
# 12: side 40, below 22.5 mm at S 80, p 6) — together, on three packings of their own, to
# set against the table's three reference packings (docs/studies/2026-12-12-fidelity/README.md "The presets").
#
#   bash docs/studies/fidelity-paper-preset/run.sh        make the missing runs (one thread
#                                                          each, in turn), then the table
#
# It uses the paper-case study's frozen program and data (fidelity-paper/run.sh builds them
# in its work folder, $TBMDEM_STUDY_DIR), so that the runs are cut by the same engine, from
# the same material files, as the table they are compared with; the finished runs are
# committed in runs/ beside this script and read back (a run file is taken only by the
# inputs that made it). The reference flags spell out the interim `paper` preset for a
# single-pass cut (steady 60 mm, side 0.5·max(S, 40 mm), below 0.5·max(5p, 45 mm)); since
# the relieved-pass check the preset cuts the full default margins (the relieved-pass check,
# docs/studies/2026-12-12-fidelity/README.md "The presets"), and these flags still cut the blocks below.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../../.." && pwd)"
PAPER_WORK="$(realpath -m "${TBMDEM_STUDY_DIR:-$REPO/build/studies/fidelity-paper}")"
WORK="$(realpath -m "${TBMDEM_PRESET_STUDY_DIR:-$REPO/build/studies/fidelity-paper-preset}")"
STUDY=(study fidelity --preset paper --case 80,6 --single-pass --threads 1 --material granite-paper
       --knobs '' --seeds 3 --reference-steady-mm 60 --reference-side-margin-mm 40
       --reference-depth-margin-mm 22.5 --out out --resume --json)

[ -x "$PAPER_WORK/tbm" ] || TBMDEM_STUDY_DIR="$PAPER_WORK" bash "$HERE/../fidelity-paper/run.sh" plan > /dev/null
mkdir -p "$WORK/out/runs"
for f in "$HERE"/runs/fidelity-*.json; do
  [ -f "$f" ] && [ ! -f "$WORK/out/runs/$(basename "$f")" ] && cp "$f" "$WORK/out/runs/"
done
cd "$WORK"
export TBMDEM_DATA_DIR="$PAPER_WORK/data"
for k in ${RUNS:-1 2 3}; do
  nice -n 19 "$PAPER_WORK/tbm" "${STUDY[@]}" --runs "$k" > /dev/null
done
"$PAPER_WORK/tbm" "${STUDY[@]}" --runs none > /dev/null
# That frozen program leaves an empty svg for a study of seeds only (fixed since: 8ca84eb).
[ -s out/fidelity.svg ] || rm -f out/fidelity.svg
echo "run.sh: the table is in $WORK/out (fidelity.md, .csv, .json)" >&2
