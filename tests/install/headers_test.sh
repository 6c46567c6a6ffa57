#!/usr/bin/env bash
# headers_test.sh PREFIX CXX "EIGEN_INCLUDE_DIRS": every installed public header compiles alone
# with -std=c++20 -Wall -Wextra -Wpedantic -Werror, seeing only the installed include root and
# Eigen. That also proves the installed header set is closed under #include.
set -euo pipefail
prefix=$1 cxx=$2 eigen=$3
root="$prefix/include/ukemi"
flags=(-std=c++20 -Wall -Wextra -Wpedantic -Werror -fsyntax-only -I"$root")
IFS=';' read -ra eigen_dirs <<<"$eigen"
for d in "${eigen_dirs[@]}"; do flags+=(-isystem "$d"); done
mapfile -t headers < <(cd "$root" && find . -name '*.h' | sed 's|^\./||' | sort)
[ "${#headers[@]}" -ge 10 ] || { echo "headers_test: only ${#headers[@]} headers in $root" >&2; exit 1; }
export cxx
export flags_line="${flags[*]}"
# Two at a time: each one parses Eigen.
if ! printf '%s\n' "${headers[@]}" | xargs -P 2 -I{} bash -c \
    'printf "#include \"%s\"\n" "$1" | $cxx $flags_line -x c++ - -o /dev/null ||
     { echo "headers_test: $1 does not compile alone" >&2; exit 1; }' _ {}; then
  exit 1
fi
echo "headers_test: ${#headers[@]} headers compile alone"
