#!/usr/bin/env bash
# A cutter 100 times slower than the default, on the small scene of
# stability_cut_tests: its mean forces against the default's 3-seed scatter. The
# default speed is the presets' quasi-static 0.27 v* (0.627 m/s for the scene's rock).
# Usage: tests/benchmarks/slow_cutter.sh [FACTOR [BASE_M_S [SEEDS [CHECKPOINT_DIR [THREADS]]]]]   (default 100;
# 10 for a quicker look; SEEDS, e.g. 1,2,3: the slow cut on these packings, their mean against
# the default; CHECKPOINT_DIR: every cut checkpoints there every 5 minutes, and the same command
# started again resumes it — the 100x cut takes hours; a finished cut keeps its last
# checkpoint there, so starting again after it makes at most 5 minutes of it again; THREADS,
# 2 by default: e.g. SEEDS 1 and 2 on one thread each side by side, in folders of their own,
# then all checkpoints in one folder and SEEDS 1,2,3 for the check — the same bits on any count)
# Cost: the slow cut takes FACTOR times the steps of one default cut (~0.74 M steps at
# 0.627 m/s, ~1 min on two cores): factor 10 took 7.5 M steps and 21 min on two cores
# (2026-12-13), factor 100 is ~74 M steps: ~1.5 h per packing on one thread (13,300 steps/s
# once it cuts, 2026-12-14), so THREADS 1 with one packing per core is the cheaper way.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
TBMDEM_SLOW_FACTOR=${1:-100} TBMDEM_SLOW_BASE_M_S=${2:-} TBMDEM_SLOW_SEEDS=${3:-} \
  TBMDEM_SLOW_CHECKPOINT_DIR=${4:-} TBMDEM_SLOW_THREADS=${5:-} build/bin/stability_cut_tests --gtest_also_run_disabled_tests \
  --gtest_filter='CuttingExtremes.DISABLED_SlowCutterAgreesWithTheDefaultWithinTheSeedScatter'
