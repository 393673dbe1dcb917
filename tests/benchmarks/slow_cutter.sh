#!/usr/bin/env bash
# A cutter 100 times slower than the default (issue 8), on the small scene of
# stability_cut_tests: its mean forces against the default's 3-seed scatter.
# Usage: tests/benchmarks/slow_cutter.sh [FACTOR]   (default 100; 10 for a quicker look)
# Cost: the slow cut takes FACTOR times the steps of one default cut.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
TBMDEM_SLOW_FACTOR=${1:-100} build/bin/stability_cut_tests --gtest_also_run_disabled_tests \
  --gtest_filter='CuttingExtremes.DISABLED_SlowCutterAgreesWithTheDefaultWithinTheSeedScatter'
