#!/bin/bash
# The relieved-pass check of the `paper` preset: the paper-case fidelity table and
# the preset check are of the unrelieved pass alone (`--single-pass`); the force `tbm cut` and
# `tbm design`'s DEM stage report is the relieved pass's (the second cut, at spacing S beside
# the first groove). Three arms, both passes, three packings each (docs/studies/2026-12-12-fidelity/README.md "The presets"):
#
#   A  the reference: steady 120 mm, full margins (side 80, below 45 mm at S 80, p 6)
#   B  the `paper` preset as a two-pass cut took it: steady 60 mm, full margins (it passed:
#      the preset since this check, for every cut)
#   C  steady 60 mm and the half margins (side 40, below 22.5 mm), which the interim preset
#      took for an unrelieved cut alone: may a two-pass cut take them too? (No: it failed, and
#      the preset dropped them from every cut.)
#
#   bash docs/studies/fidelity-paper-relieved/run.sh start     two workers in the background
#   bash docs/studies/fidelity-paper-relieved/run.sh status    what is in, running, left
#   bash docs/studies/fidelity-paper-relieved/run.sh harvest   copy the finished runs (and each
#                                                               arm's table once its 3 are in) here
#   bash docs/studies/fidelity-paper-relieved/run.sh compare   the arms' means against each other,
#                                                               from the run files here (compare.awk)
#
# Cost (CPU s of one thread, measured): A 4,739-5,102, B 2,390-2,669, C 1,136-1,329
# per packing, 26,200 in all: two workers take the runs longest first, each the next one no
# worker has locked (worker A waits for the paper-case study's workers to end first): ~3.7 h
# on two idle cores. The reading and the rule: docs/studies/2026-12-12-fidelity/README.md "The presets". Each run is a single-threaded
# `tbm study fidelity --knobs '' --seeds 3 --runs K` at the lowest priority with the
# paper-case study's frozen program and data (fidelity-paper/run.sh builds them in
# $TBMDEM_STUDY_DIR), so the arms are cut by the engine and the material files of the table
# they extend; a cut checkpoints every 5 minutes and `start` again resumes it (a kept machine
# loses at most that much). Finished runs are committed in runs-A/, runs-B/, runs-C/ beside
# this script and read back (a run file is taken only by the inputs that made it). The work
# folder is $TBMDEM_RELIEVED_STUDY_DIR, by default fidelity-paper-relieved beside the
# paper-case study's ($TBMDEM_STUDY_DIR, default build/studies/fidelity-paper).
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../../.." && pwd)"
PAPER_WORK="$(realpath -m "${TBMDEM_STUDY_DIR:-$REPO/build/studies/fidelity-paper}")"
WORK="$(realpath -m "${TBMDEM_RELIEVED_STUDY_DIR:-$(dirname "$PAPER_WORK")/fidelity-paper-relieved}")"
ARMS="A B C"
JOBS="A:1 A:2 A:3 B:1 B:2 B:3 C:1 C:2 C:3"  # every run, the longest (A) first

say() { echo "run.sh: $*" >&2; }
source "$HERE/../runs_left.sh"

arm_flags() {  # the reference of each arm, spelled out (the frozen program's `paper` is steady 120, 80 / 45)
  case "$1" in
    A) echo "--reference-steady-mm 120 --reference-side-margin-mm 80 --reference-depth-margin-mm 45" ;;
    B) echo "--reference-steady-mm 60 --reference-side-margin-mm 80 --reference-depth-margin-mm 45" ;;
    C) echo "--reference-steady-mm 60 --reference-side-margin-mm 40 --reference-depth-margin-mm 22.5" ;;
  esac
}

study() {  # study ARM ARGS...: the arm's study in its own folder of the work folder
  local arm=$1; shift
  (cd "$WORK/$arm" && TBMDEM_DATA_DIR="$PAPER_WORK/data" "$PAPER_WORK/tbm" study fidelity --preset paper --case 80,6 \
     --threads 1 --material granite-paper --knobs '' --seeds 3 $(arm_flags "$arm") --out out --resume --json "$@")
}

prepare() {
  [ -x "$PAPER_WORK/tbm" ] || TBMDEM_STUDY_DIR="$PAPER_WORK" bash "$HERE/../fidelity-paper/run.sh" plan > /dev/null
  for arm in $ARMS; do
    mkdir -p "$WORK/$arm/out/runs"
    for f in "$HERE/runs-$arm"/fidelity-*.json; do  # the committed runs, where the work folder has none
      [ -f "$f" ] && [ ! -f "$WORK/$arm/out/runs/$(basename "$f")" ] && cp "$f" "$WORK/$arm/out/runs/"
    done
  done
  true
}

# The runs of ARM still to make, as tbm itself sees them (a run file made with other inputs
# is no run): `--runs none` makes nothing, and writes the arm's table once all are in.
missing() {
  local said
  said=$(study "$1" --runs none 2>&1 > /dev/null) || { say "tbm refused to read arm $1: $said"; exit 2; }
  runs_still_to_make "$said"
}
still_missing() { [[ " $(missing "$1" | tr '\n' ' ') " == *" $2 "* ]]; }  # still_missing ARM K

worker() {  # worker NAME JOBS...: each job ARM:K, made in turn unless tbm has its run already
  echo 19 > /proc/self/autogroup 2> /dev/null || true
  renice -n 19 -p $$ > /dev/null  # the lowest priority, for every run this worker starts
  local name=$1 job arm k rc lock waited=""; shift
  for job in "$@"; do
    arm=${job%:*} k=${job#*:}
    # Both workers list every run: the first to lock it makes it, unless tbm has it already;
    # the other goes on to its next. The run's tbm holds the lock too, so it outlives a killed
    # worker while that run goes on, and dies with it (a stopped machine leaves none behind).
    # A run that fails, or whose arm tbm could not read, is left to the next `start`.
    exec {lock}> "$WORK/$arm/run-$k.lock"
    if ! flock -n "$lock" || ! still_missing "$arm" "$k"; then
      exec {lock}>&-; continue
    fi
    while [ "$name" = A ] && [ -z "$waited" ] && pgrep -f "fidelity-paper/run.sh worker" > /dev/null; do
      sleep 60  # two single-thread workers on two cores: A waits for the table's own to end
    done
    waited=yes
    echo "=== $arm run $k start $(date -u +%FT%TZ)"
    rc=0
    study "$arm" --runs "$k" > /dev/null || rc=$?
    echo "=== $arm run $k rc $rc end $(date -u +%FT%TZ)"
    exec {lock}>&-
  done
  for arm in $ARMS; do missing "$arm" > /dev/null; done  # each arm's table, once its runs are in
}

RUNNING="fidelity --preset paper --case 80,6 --threads 1"  # the arms' runs (the table's have --single-pass here)
workers_running() { pgrep -f "fidelity-paper-relieved/run.sh worker" > /dev/null || pgrep -f "$RUNNING" > /dev/null; }

case "${1:-status}" in
  start)
    prepare
    if workers_running; then say "workers are running already (run.sh status)."; exit 2; fi
    # One list, longest runs first: each worker takes the next run no worker has locked.
    (setsid bash "$HERE/run.sh" worker A $JOBS >> "$WORK/worker-A.log" 2>&1 &)
    (setsid bash "$HERE/run.sh" worker BC $JOBS >> "$WORK/worker-BC.log" 2>&1 &)
    say "started: worker A (after the paper-case study's workers) and worker BC; logs in $WORK" ;;
  worker) shift; worker "$@" ;;
  status)
    prepare
    for arm in $ARMS; do
      echo "arm $arm ($(arm_flags "$arm")): left: $(missing "$arm" | tr '\n' ' ')"
    done
    pgrep -af "fidelity-paper-relieved/run.sh worker" || echo "no worker is running"
    pgrep -af "$RUNNING" || echo "no run is running" ;;
  harvest)
    for arm in $ARMS; do
      mkdir -p "$HERE/runs-$arm"
      for f in "$WORK/$arm"/out/runs/fidelity-*.json; do [ -f "$f" ] && cp "$f" "$HERE/runs-$arm/"; done
      for f in fidelity.md fidelity.csv fidelity.json; do
        [ -f "$WORK/$arm/out/$f" ] && cp "$WORK/$arm/out/$f" "$HERE/fidelity-$arm.${f#*.}"
      done
    done
    say "$(ls "$HERE"/runs-?/*.json 2> /dev/null | wc -l) of 9 run files in $HERE/runs-A, -B, -C" ;;
  compare) awk -f "$HERE/compare.awk" "$HERE"/runs-?/fidelity-*.json ;;
  *) say "usage: run.sh start | status | harvest | compare"; exit 2 ;;
esac
