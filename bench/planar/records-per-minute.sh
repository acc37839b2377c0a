#!/usr/bin/env bash
# Planar record throughput of `tlp-surge fatigue --model planar`: 3-hour irregular sea (JONSWAP
# Hs 6 m, Tp 10 s) at 0.1 s output on the MIT/NREL 5-MW TLP planar case, one thread. The cost
# of one record is the difference of the whole process's CPU time (user + system) between a
# run of SEEDS_B and one of SEEDS_A seeds, divided by SEEDS_B - SEEDS_A: the sea state's
# set-up (statics, Haskind damping, simulators) is paid once in both and cancels.
# Prints CPU seconds per record and records per CPU-minute, and the ratio to issue P's target
# of 0.1 s per record. Not run by CI.
# Usage: bench/planar/records-per-minute.sh [SEEDS_A] [SEEDS_B]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
A="${1:-2}"
B="${2:-10}"
cargo build --release --quiet -p tlp-surge-cli
mkdir -p target/planar-bench
CASE=target/planar-bench/planar-dt0.1.toml
sed -e 's/^dt_s = 0.25 .*/dt_s = 0.1/' cases/mit-nrel-5mw-tlp-planar.toml > "$CASE"
grep -q '^dt_s = 0.1$' "$CASE"
TIMEFORMAT="%U %S"
run() {
  { time target/release/tlp-surge fatigue --model planar --case "$CASE" --hs 6 --tp 10 \
      --duration 10800 --seeds "$1" --threads 1 --json > "target/planar-bench/seeds-$1.json" ; } 2>&1
}
read -r ua sa < <(run "$A")
read -r ub sb < <(run "$B")
python3 - "$ua" "$sa" "$ub" "$sb" "$A" "$B" <<'PY'
import sys
ua, sa, ub, sb = map(float, sys.argv[1:5]); a, b = int(sys.argv[5]), int(sys.argv[6])
per = ((ub + sb) - (ua + sa)) / (b - a)
print(f"planar records of 10800 s at 0.1 s (108,000 samples each), one thread")
print(f"{a} seeds: CPU {ua + sa:.2f} s; {b} seeds: CPU {ub + sb:.2f} s")
print(f"per record: {per:.3f} s CPU = {60 / per:.0f} records per CPU-minute "
      f"(issue P target 0.1 s: {0.1 / per:.2f}x of it)")
PY
