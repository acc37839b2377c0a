#!/usr/bin/env bash
# Full-record throughput of `tlp-surge fatigue`: 3-hour irregular sea (JONSWAP Hs 6 m, Tp 10 s) at
# 0.1 s on the MIT/NREL 5-MW TLP, set-down tendon model, tension, rainflow, Miner; records per
# core-minute with one thread, and the wall-clock scaling from one to two threads (same study:
# the numbers are identical, only the time differs). Not run by CI.
# Usage: bench/fatigue/records-per-minute.sh [SEEDS]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
SEEDS="${1:-8}"
cargo build --release --quiet -p tlp-surge-cli
mkdir -p target/fatigue-bench
CASE=target/fatigue-bench/mit-dt0.1.toml
sed -e 's/^dt_s = 0.25 .*/dt_s = 0.1/' cases/mit-nrel-5mw-tlp.toml > "$CASE"
grep -q '^dt_s = 0.1$' "$CASE"
run() {
  local t0 t1
  t0=$(date +%s.%N)
  target/release/tlp-surge fatigue --case "$CASE" --hs 6 --tp 10 --duration 10800 \
    --seeds "$SEEDS" --threads "$1" --json > "target/fatigue-bench/threads-$1.json"
  t1=$(date +%s.%N)
  echo "$t0 $t1"
}
read -r a0 a1 < <(run 1)
read -r b0 b1 < <(run 2)
python3 - "$a0" "$a1" "$b0" "$b1" "$SEEDS" <<'PY'
import json, sys
a0, a1, b0, b1 = map(float, sys.argv[1:5]); seeds = int(sys.argv[5])
one = json.load(open("target/fatigue-bench/threads-1.json"))
two = json.load(open("target/fatigue-bench/threads-2.json"))
assert one["sea_states"] == two["sea_states"] and one["annual_damage"] == two["annual_damage"]
print(f"{seeds} records of 10800 s at 0.1 s (108,000 samples each)")
print(f"1 thread : {one['records_per_core_minute']:.0f} records per core-minute "
      f"(wall {a1 - a0:.2f} s incl. start-up)")
print(f"2 threads: {two['records_per_core_minute']:.0f} records per core-minute, wall "
      f"{b1 - b0:.2f} s: speed-up {(a1 - a0) / (b1 - b0):.2f}x on 2 threads")
print("results identical for 1 and 2 threads:", one["sea_states"] == two["sea_states"])
PY
