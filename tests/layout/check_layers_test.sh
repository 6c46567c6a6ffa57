#!/usr/bin/env bash
# The layer check can fail: on a small tree with a lower and an upper folder, a public client
# and an unlisted folder, it must report exactly the upward include, the client's internal
# include and the unlisted folder, and pass once they are gone.
set -euo pipefail
check=$(cd "$(dirname "$0")" && pwd)/check_layers.sh
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree"/{low,high,app,include/ukemi,stray,tests}
cat >"$tree/layers.txt" <<'LAYERS'
low            # comment
high
include/ukemi
app public
LAYERS
echo '#pragma once' >"$tree/low/a.h"
printf '#include "high/b.h"\n#include <vector>\n' >"$tree/low/a.cc"  # upward
printf '#include "low/a.h"\n' >"$tree/high/b.h"
printf '#include "high/b.h"\n' >"$tree/include/ukemi/api.h"
printf '#include "ukemi/api.h"\n#include "app/own.h"\n#include "low/a.h"\n' >"$tree/app/main.cc"
echo '#pragma once' >"$tree/app/own.h"
echo '#include "low/a.h"' >"$tree/stray/c.cc"
printf '#include "app/own.h"\n' >"$tree/tests/t.cc"  # tests may include anything

rc=0
out=$(bash "$check" "$tree" "$tree/layers.txt") || rc=$?
expected="app/main.cc:3: includes \"low/a.h\" (low): app uses only the public headers ukemi/...
low/a.cc:1: includes \"high/b.h\" (high, layer 2) from low (layer 1): the arrow runs upward
stray/c.cc: its folder is not in $tree/layers.txt (place it in the dependency order)"
if [ "$rc" -ne 1 ] || [ "$(sort <<<"$out")" != "$(sort <<<"$expected")" ]; then
  echo "check_layers.sh did not report the three faults (rc $rc):"
  echo "$out"
  exit 1
fi
sed -i '1d' "$tree/low/a.cc"
sed -i '3d' "$tree/app/main.cc"
rm -r "$tree/stray"
out=$(bash "$check" "$tree" "$tree/layers.txt") || { echo "clean tree refused: $out"; exit 1; }
echo "check_layers.sh: the three faults found, the clean tree passes"
