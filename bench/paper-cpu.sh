#!/usr/bin/env bash
# CPU time (user + system, whole process, all threads) of `tlp-surge paper`, an older binary
# against this one, runs alternated so that both see the same machine load (issue 23, item 5:
# target under 1.5 s). Prints each binary's median CPU time, the ratio old/new, and checks
# that the two output folders are byte-identical (`diff -r`: results.json, report.md, tables
# and every figure).
#
# Usage: bench/paper-cpu.sh OLD_BINARY [NEW_BINARY] [RUNS]
#   NEW_BINARY defaults to target/release/tlp-surge (built here), RUNS to 5.
# Keep a copy of the binary before a change, e.g. `cp target/release/tlp-surge /tmp/old`.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
OLD="${1:?usage: bench/paper-cpu.sh OLD_BINARY [NEW_BINARY] [RUNS]}"
NEW="${2:-}"
RUNS="${3:-5}"
if [ -z "$NEW" ]; then
  cargo build --release --quiet -p tlp-surge-cli
  NEW=target/release/tlp-surge
fi
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
cpu() { # binary output-folder -> CPU seconds (user + system)
  rm -rf "$2"
  /usr/bin/time -f '%U %S' -o "$OUT/time" "$1" paper --out "$2" >/dev/null
  awk '{ printf "%.2f\n", $1 + $2 }' "$OUT/time"
}
old_times=()
new_times=()
for ((i = 0; i < RUNS; i++)); do
  old_times+=("$(cpu "$OLD" "$OUT/old")")
  new_times+=("$(cpu "$NEW" "$OUT/new")")
done
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
old_m="$(median "${old_times[@]}")"
new_m="$(median "${new_times[@]}")"
echo "old $OLD: CPU [s] ${old_times[*]} (median $old_m)"
echo "new $NEW: CPU [s] ${new_times[*]} (median $new_m)"
awk -v o="$old_m" -v n="$new_m" 'BEGIN { printf "ratio old/new: %.2fx\n", o / n }'
if diff -r "$OUT/old" "$OUT/new" >/dev/null; then
  echo "outputs: byte-identical (diff -r)"
else
  echo "outputs: DIFFER" >&2
  diff -r "$OUT/old" "$OUT/new" | head -20 >&2
  exit 1
fi
