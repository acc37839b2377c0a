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
# CPU time (user + system) of the whole process, from bash's `time`: on a busy shared machine
# wall-clock time overstates the cost; the CLI's own records_per_core_minute is wall x threads.
TIMEFORMAT="%U %S %R"
run() {
  { time target/release/tlp-surge fatigue --case "$CASE" --hs 6 --tp 10 --duration 10800 \
      --seeds "$SEEDS" --threads "$1" --json > "target/fatigue-bench/threads-$1.json" ; } 2>&1
}
read -r u1 s1 w1 < <(run 1)
read -r u2 s2 w2 < <(run 2)
python3 - "$u1" "$s1" "$w1" "$u2" "$s2" "$w2" "$SEEDS" <<'PY'
import json, sys
u1, s1, w1, u2, s2, w2 = map(float, sys.argv[1:7]); seeds = int(sys.argv[7])
one = json.load(open("target/fatigue-bench/threads-1.json"))
two = json.load(open("target/fatigue-bench/threads-2.json"))
assert one["sea_states"] == two["sea_states"] and one["annual_damage"] == two["annual_damage"]
print(f"{seeds} records of 10800 s at 0.1 s (108,000 samples each)")
print(f"1 thread : {seeds * 60 / (u1 + s1):.0f} records per CPU-minute (CPU {u1 + s1:.2f} s, "
      f"wall {w1:.2f} s; CLI wall-clock figure {one['records_per_core_minute']:.0f})")
print(f"2 threads: {seeds * 60 / (u2 + s2):.0f} records per CPU-minute (CPU {u2 + s2:.2f} s, "
      f"wall {w2:.2f} s): wall-clock speed-up {w1 / w2:.2f}x")
print("results identical for 1 and 2 threads:", one["sea_states"] == two["sea_states"])
PY
