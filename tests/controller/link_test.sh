#!/usr/bin/env bash
# No controller library links Simbody: the link line of controller_link_probe (every
# ukemi_controller_* library, nothing else) names no SimTK library, and neither does the
# probe's binary (ldd). The same reading of the `ukemi` executable's link line must find
# SimTK, so the test fails if it cannot read link lines.
#
#   tests/controller/link_test.sh BUILD_DIR
set -euo pipefail
build=$1

link_line() {  # TARGET_OUTPUT_NAME → its link command's libraries, from Ninja or Makefiles
  local name=$1
  if [ -f "$build/build.ninja" ]; then
    awk -v t="bin/$name" '
      $1 == "build" && index($2, t ":") == 1 { on = 1; next }
      on && $1 == "build" { exit }
      on && $1 == "LINK_LIBRARIES" { sub(/^[ \t]*LINK_LIBRARIES = /, ""); print; exit }
    ' "$build/build.ninja"
  else
    cat "$(find "$build" -path "*CMakeFiles/$name.dir/link.txt" | head -n 1)"
  fi
}

probe=$(link_line controller_link_probe)
ukemi=$(link_line ukemi)
[ -n "$probe" ] || { echo "no link line found for controller_link_probe in $build"; exit 1; }
grep -q 'SimTK' <<<"$ukemi" || { echo "cannot read link lines: ukemi's names no SimTK library"; exit 1; }
grep -q 'libukemi_controller_fall' <<<"$probe" || { echo "the probe does not link the fall controller: $probe"; exit 1; }
if grep -o '[^ ]*SimTK[^ ]*' <<<"$probe"; then
  echo "a controller library links Simbody (above); controller_link_probe's link line: $probe"
  exit 1
fi
if ldd "$build/bin/controller_link_probe" | grep SimTK; then
  echo "controller_link_probe loads Simbody (above)"
  exit 1
fi
echo "no controller library links Simbody ($(wc -w <<<"$probe") link items checked)"
