#!/usr/bin/env bash
# Arrows one way: every #include of the library and the tool points to its own folder or to a
# folder below it in cmake/layers.txt, and a folder marked `public` includes only the public
# headers (ukemi/...). Prints one line per include that runs upward, then exits 1; exits 0 when
# there is none.
#
#   tests/layout/check_layers.sh [REPO [LAYERS]]   (default: this checkout, REPO/cmake/layers.txt)
set -euo pipefail
repo=$(cd "${1:-$(dirname "$0")/../..}" && pwd)
layers=${2:-$repo/cmake/layers.txt}
[ -f "$layers" ] || { echo "check_layers: no layer list at $layers" >&2; exit 2; }

cd "$repo"
# Sources: every tracked (or, outside git, every) .h/.cc/.cpp/.hpp file outside tests/, bench/.
if git -C "$repo" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.h' '*.cc' '*.hpp' '*.cpp' '*.h.in')
else
  mapfile -t files < <(find . -type f \( -name '*.h' -o -name '*.cc' -o -name '*.hpp' -o -name '*.cpp' -o -name '*.h.in' \) | sed 's#^\./##')
fi

awk -v layers="$layers" '
  BEGIN {
    n = 0
    while ((getline line < layers) > 0) {
      sub(/#.*/, "", line)
      if (line ~ /^[ \t]*$/) continue
      ++n
      k = split(line, w, /[ \t]+/)
      for (i = 1; i <= k; ++i) {
        if (w[i] == "") continue
        if (w[i] == "public") { public[n] = 1; continue }
        if (w[i] == "exempt") { exempt[n] = 1; continue }
        level[w[i]] = n; folder_of_line[n] = (folder_of_line[n] == "" ? w[i] : folder_of_line[n] " " w[i])
      }
    }
    bad = 0
  }
  # The entry of path p: the longest listed folder that is p or a parent of p.
  function entry(p,   q) {
    q = p
    while (q != "" && q != ".") {
      if (q in level) return q
      if (q !~ /\//) break
      sub(/\/[^\/]*$/, "", q)
    }
    return ""
  }
  function dir_of(p) { if (p !~ /\//) return "."; sub(/\/[^\/]*$/, "", p); return p }
  FNR == 1 {
    file = FILENAME
    own = entry(dir_of(file))
    skip = own == "" ? 0 : ((level[own] in exempt) ? 1 : 0)
    if (own == "" && file !~ /^(tests|bench)\//) {
      printf "%s: its folder is not in %s (place it in the dependency order)\n", file, layers
      bad = 1
      skip = 1
    }
    if (file ~ /^(tests|bench)\//) skip = 1
  }
  skip { next }
  /^[ \t]*#[ \t]*include[ \t]*["<]/ {
    inc = $0
    sub(/^[ \t]*#[ \t]*include[ \t]*/, "", inc)
    quoted = substr(inc, 1, 1) == "\""
    sub(/^["<]/, "", inc); sub(/[">].*$/, "", inc)
    if (!quoted && inc !~ /^ukemi\//) next           # the standard library and third parties
    target = inc ~ /^ukemi\// ? "include/" inc : inc
    if (!(target in exists)) exists[target] = (system("test -e \"" target "\"") == 0)
    if (!exists[target]) {
      rel = dir_of(file) "/" inc
      if (system("test -e \"" rel "\"") == 0) target = rel
    }
    to = entry(dir_of(target))
    if (to == "") {
      if (inc ~ /^ukemi\//) to = "include/ukemi"   # generated public headers (version.h)
      else next                                   # a system header written with quotes
    }
    from_level = level[own]; to_level = level[to]
    if (public[from_level] && to != own && to != "include/ukemi") {
      printf "%s:%d: includes \"%s\" (%s): %s uses only the public headers ukemi/...\n", file, FNR, inc, to, own
      bad = 1
    } else if (to_level > from_level) {
      printf "%s:%d: includes \"%s\" (%s, layer %d) from %s (layer %d): the arrow runs upward\n", file, FNR, inc, to, to_level, own, from_level
      bad = 1
    }
  }
  END { exit bad }
' "${files[@]}"
