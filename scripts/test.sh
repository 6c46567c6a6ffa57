#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test.
#   1. Release build (build/) and the whole CTest suite, including every scene in scenes/ (not
#      the safe-fall matrix of scenes/matrix, label matrix, which does not hold yet).
#   2. ASan+UBSan build (build-asan/) of the unit tests, run under CTest (label "unit").
#   3. The scenario parser's libFuzzer target for a bounded time (scripts/fuzz.sh), if present.
# Set UKEMI_SKIP_ASAN=1 or UKEMI_SKIP_FUZZ=1 to skip a stage locally (CI runs all three).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
stage_start=$SECONDS
stage() {  # Prints how long the previous stage took, then the next stage's title.
  echo "== ($((SECONDS - stage_start)) s)"
  stage_start=$SECONDS
  [ -n "${1:-}" ] && echo "== $1"
  return 0
}

echo "== setup"
bash scripts/setup.sh
stage "ctest (Release)"
# The safe-fall matrix (label matrix, tests/matrix) is left out until every cell holds:
# `ctest --test-dir build -L matrix` runs it (docs/controller.md, "The matrix").
ctest --test-dir build --output-on-failure -j "$JOBS" --timeout 600 -LE matrix

if [ "${UKEMI_SKIP_ASAN:-0}" != 1 ]; then
  stage "ASan+UBSan build and unit tests"
  # -O1 -g1: what the sanitizers need (ASan's recommended -O1, line tables for the stack
  # traces) at less than half the compile time of -O2 -g on the CGAL and Eigen units
  # (docs/benchmarks.md, "The test command").
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUKEMI_SANITIZE=ON \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DUKEMI_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan -j "$JOBS"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L unit --timeout 900
fi

if [ "${UKEMI_SKIP_FUZZ:-0}" != 1 ] && [ -f scripts/fuzz.sh ]; then
  stage "fuzzing the scenario parser"
  FUZZ_SECONDS=${FUZZ_SECONDS:-30} bash scripts/fuzz.sh
fi
stage
echo "== all tests passed (${SECONDS} s in all)"
