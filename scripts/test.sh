#!/usr/bin/env bash
# The test command: installs what is missing, builds Release, runs the whole test
# suite, then builds and runs it again under AddressSanitizer + UBSan (build-asan/).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
JOBS=$(nproc 2>/dev/null || echo 2)
started=$SECONDS
ctest --test-dir build --output-on-failure -j"$JOBS"
echo "tbmdem: Release test suite ran in $((SECONDS - started)) s" >&2

echo "tbmdem: sanitizer build (address + undefined) of the test suite" >&2
started=$SECONDS
# -O1 -g1 (line tables for the sanitizers' stack traces) compiles in about half the
# time of RelWithDebInfo's -O2 -g; the tree holds only the suites that run here.
GENERATOR=()
[ -f build-asan/CMakeCache.txt ] || ! command -v ninja > /dev/null || GENERATOR=(-G Ninja)  # as setup.sh's
cmake -S . -B build-asan "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
      -DTBMDEM_SANITIZE=ON >&2
cmake --build build-asan -j"$JOBS" >&2
echo "tbmdem: sanitizer build configured and built in $((SECONDS - started)) s" >&2
started=$SECONDS
# The install/consumer test and benchmarks need no second run under sanitizers.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$JOBS" -LE "no-sanitizer"
echo "tbmdem: sanitizer test suite ran in $((SECONDS - started)) s" >&2
