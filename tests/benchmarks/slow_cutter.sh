#!/usr/bin/env bash
# A cutter 100 times slower than the default (issue 8), on the small scene of
# stability_cut_tests: its mean forces against the default's 3-seed scatter. The
# default speed is the presets' quasi-static 0.27 v* (0.627 m/s for the scene's rock).
# Usage: tests/benchmarks/slow_cutter.sh [FACTOR [BASE_M_S]]   (default 100; 10 for a quicker look)
# Cost: the slow cut takes FACTOR times the steps of one default cut (~1.3 M steps
# at 0.627 m/s: factor 100 is ~130 M steps of ~400 spheres, ~1.5 h on two cores).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
TBMDEM_SLOW_FACTOR=${1:-100} TBMDEM_SLOW_BASE_M_S=${2:-} build/bin/stability_cut_tests --gtest_also_run_disabled_tests \
  --gtest_filter='CuttingExtremes.DISABLED_SlowCutterAgreesWithTheDefaultWithinTheSeedScatter'
