#!/usr/bin/env bash
# Peak memory per output sample of whole `tlp-surge free` processes (issue 7, section 4).
#
# For each record length (1,000,000 samples: a smooth FFT length; 1,000,001 = 101 x 9901: a
# length with a large prime factor) and each method count (1: rk4; 8: every method of the
# undamped free case), it runs the release binary under /usr/bin/time -v and prints the
# maximum resident set size divided by the number of output samples and by the methods kept,
# first with the analysis only (--json, nothing written), then writing the output folder
# (--out: series.csv, spectra.csv, summary.json). The target: at most 64 bytes per output
# sample per method kept, with one method too. The process baseline (binary, stack, a few
# MB) is included, so short records read high.
#
# With LONG=1 it also runs 10,000,000 samples (the issue's figure, where the baseline weighs
# less) with one method, analysis only and writing (about a minute).
#
# Usage: [LONG=1] bench/memory-per-sample.sh [BINARY]   (default target/release/tlp-surge, built here)
# A second binary (e.g. one built from an older commit) can be given to compare before/after.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
BIN="${1:-}"
if [ -z "$BIN" ]; then
  cargo build --release --quiet -p tlp-surge-cli
  BIN=target/release/tlp-surge
fi
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
printf '%-10s %-8s %-6s %12s %14s %18s %9s\n' samples methods mode "peak RSS" "B/sample" "B/sample/method" "wall [s]"
SPECS=("1000000 9999.99 1 8" "1000001 10000 1 8")
if [ "${LONG:-0}" = 1 ]; then SPECS+=("10000000 99999.99 1"); fi
for spec in "${SPECS[@]}"; do
  set -- $spec
  samples=$1
  duration=$2
  shift 2
  for methods in "$@"; do
    if [ "$methods" = 1 ]; then sel=(--method rk4); else sel=(); fi
    for mode in json out; do
      if [ "$mode" = json ]; then io=(--json); else io=(--json --out "$OUT/run" --overwrite); fi
      /usr/bin/time -v "$BIN" free "${sel[@]}" --duration "$duration" --output-dt 0.01 \
        --max-samples 100000000 "${io[@]}" >"$OUT/stdout" 2>"$OUT/time" || {
        cat "$OUT/time" >&2
        exit 1
      }
      # The run must have produced what was asked.
      python3 - "$OUT/stdout" "$samples" "$methods" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
assert len(doc["methods"]) == int(sys.argv[3]), doc["methods"].keys()
PY
      if [ "$mode" = out ]; then
        rows=$(($(wc -l <"$OUT/run/series.csv") - 1))
        [ "$rows" = "$samples" ] || { echo "series.csv has $rows rows, expected $samples" >&2; exit 1; }
      fi
      kb=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "$OUT/time")
      wall=$(awk '/Elapsed \(wall clock\)/ { print $NF }' "$OUT/time")
      python3 - "$samples" "$methods" "$mode" "$kb" "$wall" <<'PY'
import sys
n, m, mode, kb = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
wall = sum(float(x) * 60**i for i, x in enumerate(reversed(sys.argv[5].split(":"))))
b = kb * 1024
print(f"{n:<10} {m:<8} {mode:<6} {b / 1e6:9.1f} MB {b / n:14.1f} {b / n / m:18.1f} {wall:9.2f}")
PY
    done
  done
done
