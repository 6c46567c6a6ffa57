#!/usr/bin/env bash
# function_length.sh can fail: an 81-line function is reported, an 80-line one and a short
# method are not, and the report names the file, line and function.
set -euo pipefail
check=$(cd "$(dirname "$0")" && pwd)/function_length.sh
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
{
  echo 'int Short() { return 1; }'
  echo 'int Long() {'; for i in $(seq 1 78); do echo "  int v$i = $i;"; done; echo '  return 0;'; echo '}'
  echo 'int Edge() {'; for i in $(seq 1 77); do echo "  int w$i = $i;"; done; echo '  return 0;'; echo '}'
  echo 'struct S { int Method() const { return 2; } };'
} >"$tree/a.cc"
rc=0
out=$(bash "$check" 80 "$tree") || rc=$?
expected="$tree/a.cc:2: Long is 81 lines long (at most 80)"
[ "$rc" -eq 1 ] && [ "$out" = "$expected" ] || { echo "expected rc 1 and: $expected"; echo "got rc $rc: $out"; exit 1; }
bash "$check" 81 "$tree" >/dev/null || { echo "an 81-line function was refused at 81"; exit 1; }
echo "function_length.sh: the 81-line function found, the others pass"
