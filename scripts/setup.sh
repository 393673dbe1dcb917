#!/usr/bin/env bash
# Installs the Debian packages tbmdem needs (only those missing), then configures
# and builds the Release tree into build/ (program at build/bin/tbm).
# Sourced by scripts/main.sh and scripts/test.sh; safe to run on its own.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# One line per package, with what needs it.
TBMDEM_PACKAGES=(
  g++ cmake make ninja-build      # compiler and build systems (Ninja for build/: a clean build 236 -> 211 s on 2 cores)
  libtbb-dev                      # oneTBB: every parallel stage of the engine
  libeigen3-dev                   # Eigen: small vectors in the public API
  libboost-program-options-dev    # the tbm command line
  nlohmann-json3-dev              # JSON output
  libtomlplusplus-dev             # TOML input files
  libgtest-dev                    # GoogleTest (tests)
  libceres-dev                    # Ceres: calibration of the micro-parameters (optimizer/calibration)
  libnlopt-cxx-dev                # NLopt: the design search over spacing and penetration (optimizer/)
  gnuplot-nox                     # SVG plots of the design report (tbm report, tbm design)
  libopenmpi-dev openmpi-bin      # MPI: sweeps, calibrations and studies spread over ranks (mpirun -np K tbm ...)
)

started=$SECONDS  # each phase says how long it took, so a slow CI run shows where the time went
missing=()
for p in "${TBMDEM_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "tbmdem: installing Debian packages: ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  if ! $SUDO apt-get install -y --no-install-recommends "${missing[@]}" >&2; then
    $SUDO apt-get update >&2
    $SUDO apt-get install -y --no-install-recommends "${missing[@]}" >&2
  fi
  echo "tbmdem: packages installed in $((SECONDS - started)) s" >&2
fi

JOBS=$(nproc 2>/dev/null || echo 2)
started=$SECONDS
# A new tree is made with Ninja, which keeps both cores busy where Make waits for a
# library before compiling the files that use it; a tree made before keeps its generator.
GENERATOR=()
[ -f build/CMakeCache.txt ] || ! command -v ninja > /dev/null || GENERATOR=(-G Ninja)
cmake -S . -B build "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release ${TBMDEM_CMAKE_ARGS:-} >&2
cmake --build build -j"$JOBS" >&2
echo "tbmdem: Release build configured and built in $((SECONDS - started)) s" >&2
