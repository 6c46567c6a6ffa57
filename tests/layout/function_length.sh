#!/usr/bin/env bash
# No long functions: lists every function (or method) under FOLDER... longer than LIMIT lines,
# from its first line to its closing brace, as Universal Ctags finds them (a lambda counts in
# the function that holds it), and exits 1 if there is any.
#
#   tests/layout/function_length.sh LIMIT FOLDER...     e.g. 80 engine
set -euo pipefail
limit=$1
shift
command -v ctags >/dev/null || { echo "function_length: ctags (universal-ctags) is not installed" >&2; exit 2; }
ctags --version 2>/dev/null | grep -q 'Universal Ctags' ||
  { echo "function_length: ctags is not Universal Ctags" >&2; exit 2; }
long=$(ctags --languages=C++ --map-C++=+.h --kinds-C++=f --fields=+ne -x \
         --_xformat='%{input}|%{line}|%{end}|%{scope}|%{name}' -R "$@" |
       awk -F'|' -v limit="$limit" '$3 != "" && $3 - $2 + 1 > limit {
         name = ($4 == "" || $4 == "-" ? "" : $4 "::") $5
         printf "%s:%d: %s is %d lines long (at most %d)\n", $1, $2, name, $3 - $2 + 1, limit
       }' | sort)
if [ -n "$long" ]; then
  echo "$long"
  exit 1
fi
echo "no function longer than $limit lines in $*"
