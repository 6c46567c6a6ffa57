#!/usr/bin/env bash
# Fuzzes the scenario parser: builds tests/dsl/fuzz_parser (libFuzzer, ASan, UBSan; clang) in
# build-fuzz/ and runs it for a bounded time on the seeds (tests/dsl/fuzz_corpus, scenes/).
# Exits non-zero when the fuzzer finds a crash, a leak or a timeout (artifacts in
# build-fuzz/fuzz_artifacts/).
#
#   scripts/fuzz.sh                  30 s
#   FUZZ_SECONDS=600 scripts/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
JOBS=${JOBS:-2}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUKEMI_FUZZ=ON \
  -DCMAKE_CXX_COMPILER=clang++ -DUKEMI_BUILD_RENDER=OFF -DUKEMI_BUILD_BENCH=OFF >/dev/null
cmake --build "$BUILD" --target fuzz_parser -j "$JOBS"
mkdir -p "$BUILD/fuzz_corpus" "$BUILD/fuzz_artifacts"
# The first folder receives the inputs the fuzzer finds; the seeds in the source tree stay as
# they are.
"$BUILD/bin/fuzz_parser" "$BUILD/fuzz_corpus" tests/dsl/fuzz_corpus scenes scenes/common \
  -dict=tests/dsl/fuzz_parser.dict -max_total_time="${FUZZ_SECONDS:-30}" -timeout=5 \
  -max_len=8192 -artifact_prefix="$BUILD/fuzz_artifacts/" -print_final_stats=1
