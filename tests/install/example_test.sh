#!/usr/bin/env bash
# example_test.sh PREFIX EXAMPLE_SRC WORK CMAKE CHECK_SCRIPT: configures and builds
# examples/custom_controller against the ukemi installed in PREFIX (find_package only: no
# source tree on the include or CMake paths), runs it on the installed front_fall.fall and
# checks its summary.json (check_summary.cmake).
set -euo pipefail
prefix=$1 src=$2 work=$3 cmake=$4 check=$5
rm -rf "$work"
mkdir -p "$work"
"$cmake" -S "$src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" || { cat "$work/configure.log"; exit 1; }
"$cmake" --build "$work/build" -j 2 || exit 1
set +e
(cd "$work" && env -u UKEMI_ROBOT_PATH -u UKEMI_DATA_DIR ./build/custom_controller \
   "$prefix/share/ukemi/scenes/front_fall.fall" "$work/out" | tee "$work/stdout.txt")
code=${PIPESTATUS[0]}
set -e
case $code in 0|1) ;; *) echo "example_test: custom_controller exited $code" >&2; exit 1 ;; esac
grep -q "with external:crouch_on_tilt" "$work/stdout.txt" || { echo "example_test: no verdict line" >&2; exit 1; }
"$cmake" -DSUMMARY="$work/out/summary.json" -DEXIT_CODE="$code" -P "$check"
