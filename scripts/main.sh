#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the default design study
# (tbm design: CFM sweep, NLopt search, DEM cuts around the optimum, sizing, report
# in tbm-design/).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
exec build/bin/tbm design "$@"
