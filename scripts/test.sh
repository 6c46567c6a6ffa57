#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test.
#   1. Release build (build/) and the whole CTest suite, including every scene in scenes/.
#   2. ASan+UBSan build (build-asan/) of the unit tests, run under CTest (label "unit").
#   3. The scenario parser's libFuzzer target for a bounded time (scripts/fuzz.sh), if present.
# Set UKEMI_SKIP_ASAN=1 or UKEMI_SKIP_FUZZ=1 to skip a stage locally (CI runs all three).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}

bash scripts/setup.sh
echo "== ctest (Release)"
ctest --test-dir build --output-on-failure -j "$JOBS" --timeout 600

if [ "${UKEMI_SKIP_ASAN:-0}" != 1 ]; then
  echo "== ASan+UBSan build and unit tests"
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUKEMI_SANITIZE=ON \
        -DUKEMI_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan -j "$JOBS"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L unit --timeout 900
fi

if [ "${UKEMI_SKIP_FUZZ:-0}" != 1 ] && [ -f scripts/fuzz.sh ]; then
  echo "== fuzzing the scenario parser"
  FUZZ_SECONDS=${FUZZ_SECONDS:-30} bash scripts/fuzz.sh
fi
echo "== all tests passed"
