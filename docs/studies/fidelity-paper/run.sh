#!/bin/bash
# The paper-case fidelity study, made over several days on machines that
# are not kept: its finished runs are committed beside this script (runs/fidelity-K.json),
# and each day makes some of the others.
#
#   bash docs/studies/fidelity-paper/run.sh start [WORKERS]   make the missing runs in the background
#   bash docs/studies/fidelity-paper/run.sh status            what is done, running, left
#   bash docs/studies/fidelity-paper/run.sh harvest           copy finished runs (and, once all are
#                                                               in, the table and plot) here, to commit
#   bash docs/studies/fidelity-paper/run.sh plan              the runs left, in the order they are made
#
# Needs the Debian packages (bash scripts/main.sh or scripts/test.sh installs them). The
# work folder is $TBMDEM_STUDY_DIR (default build/studies/fidelity-paper): the program
# built from PROGRAM_COMMIT and data/ as of DATA_COMMIT, both frozen, because a run file is
# accepted only by the inputs that made it (the key: code version, flags, the contents of
# the material files) and one program must make and read every run of the table: a later
# program may key its runs otherwise (a preset's values, say), and a data file changed
# since would make every run start again. A work folder keeps the program it has. Each worker is
# one single-threaded `tbm study fidelity --runs K` at the lowest priority; a cut
# checkpoints every 5 minutes, so a worker stopped mid-run loses at most that much if
# the machine is kept, and the run if it is not.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../../.." && pwd)"
WORK="$(realpath -m "${TBMDEM_STUDY_DIR:-$REPO/build/studies/fidelity-paper}")"
DATA_COMMIT=9dc5bfc  # data/ as the committed runs read it (granite-fine added)
PROGRAM_COMMIT=1d37d84  # a tbm whose runs have the committed runs' keys and bits
RUNS=16
# The run numbers (as `tbm study` numbers them) in the order they are made: the reference
# and its seeds and the resolutions first, then the settings that would make a preset faster
# (speed ×2, steady 60 mm, Δt 0.95, margins ×0.5), then the checks of the reference (Δt 0.4,
# speed ×0.5, damping, steady 240 mm, sleeping off, margins ×1.5).
ORDER="1 2 3 4 5 9 15 7 12 6 8 10 11 16 14 13"
STUDY=(study fidelity --preset paper --case 80,6 --single-pass --threads 1 --material granite-paper
       --radii-mm 4,2 --out out --resume --json)

say() { echo "run.sh: $*" >&2; }
source "$HERE/../runs_left.sh"

prepare() {
  command -v flock > /dev/null || { say "flock is missing (apt-get install util-linux)."; exit 2; }
  command -v cmake > /dev/null || { say "cmake is missing: run bash scripts/main.sh (or scripts/test.sh) first."; exit 2; }
  for c in "$DATA_COMMIT" "$PROGRAM_COMMIT"; do
    git -C "$REPO" cat-file -e "$c^{commit}" 2> /dev/null ||
      { say "commit $c is needed and this clone lacks it (git fetch --unshallow)."; exit 2; }
  done
  mkdir -p "$WORK/out/runs"
  if [ "$(cat "$WORK/data.commit" 2> /dev/null)" != "$DATA_COMMIT" ]; then  # frozen data: whole, of this commit
    rm -rf "$WORK/data" "$WORK/data.tmp" && mkdir -p "$WORK/data.tmp"
    git -C "$REPO" archive "$DATA_COMMIT" data | tar -x -C "$WORK/data.tmp"
    mv "$WORK/data.tmp/data" "$WORK/data" && rmdir "$WORK/data.tmp" && echo "$DATA_COMMIT" > "$WORK/data.commit"
  fi
  if [ ! -x "$WORK/tbm" ]; then  # the program of PROGRAM_COMMIT, built once (~3 min on two cores)
    say "building tbm of $PROGRAM_COMMIT in $WORK/program"
    rm -rf "$WORK/program" && mkdir -p "$WORK/program/src"
    git -C "$REPO" archive "$PROGRAM_COMMIT" | tar -x -C "$WORK/program/src"
    cmake -S "$WORK/program/src" -B "$WORK/program/build" -DCMAKE_BUILD_TYPE=Release -DTBMDEM_BUILD_TESTS=OFF > /dev/null
    cmake --build "$WORK/program/build" --target tbm -j"$(nproc)" > "$WORK/program/build.log" 2>&1 ||
      { say "the build failed: $WORK/program/build.log"; exit 2; }
    cp "$WORK/program/build/bin/tbm" "$WORK/tbm.tmp" && mv "$WORK/tbm.tmp" "$WORK/tbm"
    echo "$PROGRAM_COMMIT" > "$WORK/program.commit"
  fi
  for f in "$HERE"/runs/fidelity-*.json; do  # the committed runs, where the work folder has none
    [ -f "$f" ] && [ ! -f "$WORK/out/runs/$(basename "$f")" ] && cp "$f" "$WORK/out/runs/"
  done
  true
}

# The runs still to make, in ORDER, as tbm itself sees them (a run file made with other
# inputs is no run): `--runs none` makes nothing, and writes the table when all are in.
left() {
  local said missing k
  said=$(cd "$WORK" && TBMDEM_DATA_DIR="$WORK/data" ./tbm "${STUDY[@]}" --runs none 2>&1 > /dev/null) ||
    { say "tbm refused to read the study: $said"; exit 2; }
  missing=($(runs_still_to_make "$said"))
  for k in $ORDER; do [[ " ${missing[*]} " == *" $k "* ]] && echo "$k"; done
  true
}

workers_running() { pgrep -f "fidelity-paper/run.sh worker" > /dev/null; }

worker() {  # takes run numbers from queue.txt until it is empty
  cd "$WORK"
  export TBMDEM_DATA_DIR="$WORK/data"
  echo 19 > /proc/self/autogroup 2>/dev/null || true
  while true; do
    k=$(flock queue.lock bash -c 'k=$(head -n1 queue.txt); [ -n "$k" ] && sed -i 1d queue.txt; echo $k')
    [ -z "$k" ] && break
    echo "=== run $k start $(date -u +%FT%TZ)" >> "worker-$1.log"
    rc=0
    nice -n 19 ./tbm "${STUDY[@]}" --runs "$k" >> "worker-$1.log" 2>&1 || rc=$?
    echo "=== run $k rc $rc end $(date -u +%FT%TZ)" >> "worker-$1.log"
  done
}

case "${1:-status}" in
  start)
    prepare
    if workers_running; then say "workers are running already (run.sh status)."; exit 2; fi
    left > "$WORK/queue.txt"
    if [ ! -s "$WORK/queue.txt" ]; then
      say "every run is in: the table is in $WORK/out (run.sh harvest copies it here)."
      exit 0
    fi
    say "$(wc -l < "$WORK/queue.txt") runs to make ($(tr '\n' ' ' < "$WORK/queue.txt")) in $WORK"
    for w in $(seq 1 "${2:-2}"); do
      (setsid bash "$HERE/run.sh" worker "$w" >> "$WORK/worker-$w.log" 2>&1 &)
    done ;;
  worker) worker "$2" ;;
  plan) prepare; left | tr '\n' ' '; echo ;;
  status)
    prepare
    echo "left: $(left | tr '\n' ' ')"
    echo "queued: $(tr '\n' ' ' < "$WORK/queue.txt" 2> /dev/null)"
    pgrep -af "study fidelity --preset paper --case 80,6 --single-pass" || echo "no run is running" ;;  # not the relieved check's
  harvest)
    mkdir -p "$HERE/runs"
    for f in "$WORK"/out/runs/fidelity-*.json; do [ -f "$f" ] && cp "$f" "$HERE/runs/"; done
    for f in fidelity.md fidelity.csv fidelity.json fidelity.svg; do
      [ -f "$WORK/out/$f" ] && cp "$WORK/out/$f" "$HERE/"
    done
    say "$(ls "$HERE"/runs/*.json 2> /dev/null | wc -l) of $RUNS run files in $HERE/runs" ;;
  *) say "usage: run.sh start [WORKERS] | status | harvest | plan"; exit 2 ;;
esac
