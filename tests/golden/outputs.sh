#!/usr/bin/env bash
# Behaviour unchanged? Runs every scene of scenes/ under every strategy with one `ukemi`
# binary, keeps each run's exit code, summary.json and timeseries.csv with the timing fields
# taken out, and compares two such captures run by run.
#
#   tests/golden/outputs.sh capture UKEMI_BIN DIR [SCENE...]   # default: every scenes/*.fall
#                                      (SCENE paths from the checkout's root)
#   tests/golden/outputs.sh compare DIR_BEFORE DIR_AFTER
#   tests/golden/outputs.sh tolerance DIR_BEFORE DIR_AFTER DIR_REFERENCE
#                                      (for a change that reorders floating-point work)
#
# `capture` passes $UKEMI_ARGS to every run: UKEMI_ARGS="--set simulate.integrator=rk_merson
# --set simulate.accuracy=1e-6" captures the reference, the integrator's own tolerance.
# `tolerance` takes the runs that differ between BEFORE and AFTER and requires, for each, the
# same exit code, the same verdicts (the run's and each expectation's) and every numeric metric
# of summary.json closer to BEFORE than REFERENCE (the same scenes run with the BEFORE binary at
# RK-Merson 1e-6) is: |after − before| ≤ |reference − before|, or ≤ 1e-9. It prints each
# metric that moves more, then "N of M differing runs within the integrator's tolerance".
#
# Timing fields (they differ between two runs of the same binary): in summary.json every key
# named wall_time_s, realtime_factor, controller_time_s or ending in _ms, _ms_median, _ms_max, and
# the durations ("0.89 ms") in the controller events' text;
# in timeseries.csv every column whose name ends in _ms. `compare` prints one line per run that
# differs (exit code, summary or time series), then "N of M runs identical", and exits 1 when
# any differs. Uses jq and awk (scripts/setup.sh installs both).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
STRATEGIES=(none stiff oneshot zero adaptive adaptive_mpc)
JOBS=${JOBS:-$(nproc)}

normalize_summary() {
  jq -S 'walk(if type == "object" then with_entries(select(.key |
           test("^(wall_time_s|realtime_factor|controller_time_s)$|_ms$|_ms_median$|_ms_max$")
           | not)) else . end)
         | if has("controller_events") then .controller_events |= map(.what |= gsub("[0-9.]+ ms"; "_ ms")) else . end' "$1"
}

# Blanks the timing columns; keeps every other byte.
normalize_csv() {
  awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i ~ /_ms$/) drop[i] = 1 }
                    { for (i in drop) $i = ""; print }' "$1"
}

run_one() {  # BIN DIR SCENE STRATEGY
  local bin=$1 dir=$2 scene=$3 strategy=$4 name out rc
  name=$(basename "$scene" .fall)
  out=$dir/$name/$strategy
  rm -rf "$out" && mkdir -p "$out"
  rc=0
  # shellcheck disable=SC2086  # UKEMI_ARGS is a list of arguments.
  "$bin" run "$scene" --strategy "$strategy" --out "$out/run" --quiet ${UKEMI_ARGS:-} \
    >"$out/stdout" 2>"$out/stderr" || rc=$?
  echo "$rc" >"$out/rc"
  if [ -f "$out/run/summary.json" ]; then normalize_summary "$out/run/summary.json" >"$out/summary.json"; fi
  if [ -f "$out/run/timeseries.csv" ]; then normalize_csv "$out/run/timeseries.csv" >"$out/timeseries.csv"; fi
  rm -rf "$out/run"
  echo "$name/$strategy rc=$rc"
}

case "${1:-}" in
  capture)
    [ $# -ge 3 ] || { echo "usage: $0 capture UKEMI_BIN DIR [SCENE...]" >&2; exit 2; }
    bin=$(realpath "$2") dir=$(realpath -m "$3")
    shift 3
    scenes=("$@")
    mkdir -p "$dir"
    # Scenes by their path from the checkout's root (summary.json keeps the path as given), so
    # that captures made in two checkouts compare equal.
    cd "$root"
    ((${#scenes[@]})) || scenes=(scenes/*.fall)
    export -f run_one normalize_summary normalize_csv
    for s in "${scenes[@]}"; do
      for st in "${STRATEGIES[@]}"; do printf '%s\0%s\0' "$s" "$st"; done
    done | xargs -0 -n 2 -P "$JOBS" bash -c 'run_one "$0" "$1" "$2" "$3"' "$bin" "$dir"
    ;;
  compare)
    [ $# -eq 3 ] || { echo "usage: $0 compare DIR_BEFORE DIR_AFTER" >&2; exit 2; }
    a=$2 b=$3 total=0 same=0
    for rc in "$a"/*/*/rc; do
      run=${rc#"$a"/}
      run=${run%/rc}
      total=$((total + 1))
      why=()
      if [ ! -f "$b/$run/rc" ]; then
        why+=(missing)
      else
        cmp -s "$a/$run/rc" "$b/$run/rc" || why+=("exit $(cat "$a/$run/rc") -> $(cat "$b/$run/rc")")
        for f in summary.json timeseries.csv; do
          if [ -f "$a/$run/$f" ] || [ -f "$b/$run/$f" ]; then
            cmp -s "$a/$run/$f" "$b/$run/$f" 2>/dev/null || why+=("$f differs")
          fi
        done
      fi
      if ((${#why[@]})); then
        echo "$run: ${why[*]}"
      else
        same=$((same + 1))
      fi
    done
    echo "$same of $total runs identical"
    [ "$same" -eq "$total" ] && [ "$total" -gt 0 ]
    ;;
  tolerance)
    [ $# -eq 4 ] || { echo "usage: $0 tolerance DIR_BEFORE DIR_AFTER DIR_REFERENCE" >&2; exit 2; }
    a=$2 b=$3 r=$4 differing=0 within=0
    for rc in "$a"/*/*/rc; do
      run=${rc#"$a"/}
      run=${run%/rc}
      same=1
      cmp -s "$a/$run/rc" "$b/$run/rc" || same=0
      for f in summary.json timeseries.csv; do
        if [ -f "$a/$run/$f" ] || [ -f "$b/$run/$f" ]; then
          cmp -s "$a/$run/$f" "$b/$run/$f" 2>/dev/null || same=0
        fi
      done
      ((same)) && continue
      differing=$((differing + 1))
      bad=()
      cmp -s "$a/$run/rc" "$b/$run/rc" || bad+=("exit $(cat "$a/$run/rc") -> $(cat "$b/$run/rc")")
      if [ -f "$a/$run/summary.json" ] && [ -f "$b/$run/summary.json" ] && [ -f "$r/$run/summary.json" ]; then
        verdicts='[.passed, .complete, (.expectations // [] | map(.passed))]'
        [ "$(jq -c "$verdicts" "$a/$run/summary.json")" = "$(jq -c "$verdicts" "$b/$run/summary.json")" ] ||
          bad+=("verdicts differ")
        while IFS= read -r line; do bad+=("$line"); done < <(jq -rn \
          --slurpfile A "$a/$run/summary.json" --slurpfile B "$b/$run/summary.json" \
          --slurpfile R "$r/$run/summary.json" '
          ($A[0].metrics) as $a | ($B[0].metrics) as $b | ($R[0].metrics) as $r
          | $a | keys[] as $k
          | select(($a[$k] | type) == "number" and ($b[$k] | type) == "number")
          | (($b[$k] - $a[$k]) | fabs) as $moved
          | (if ($r[$k] | type) == "number" then (($r[$k] - $a[$k]) | fabs) else 0 end) as $tol
          | select($moved > $tol and $moved > 1e-9)
          | "\($k): \($a[$k]) -> \($b[$k]) (moved \($moved), RK-Merson 1e-6 moves \($tol))"')
      else
        bad+=("summary.json missing")
      fi
      if ((${#bad[@]})); then
        printf '%s: %s\n' "$run" "${bad[*]}"
      else
        within=$((within + 1))
      fi
    done
    echo "$within of $differing differing runs within the integrator's tolerance"
    [ "$within" -eq "$differing" ]
    ;;
  *)
    sed -n '2,24p' "$0" >&2
    exit 2
    ;;
esac
