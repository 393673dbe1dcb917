#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the default study.
# Until the design study exists (issue 7) this is the engine benchmark.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
exec build/bin/tbm bench "$@"
