#!/usr/bin/env bash
# Full-record throughput of `tlp-surge fatigue`: 3-hour irregular sea (JONSWAP Hs 6 m, Tp 10 s) at
# 0.1 s on the MIT/NREL 5-MW TLP, set-down tendon model, tension, rainflow, Miner; records per
# CPU-minute with one thread for both time steppings (double-step, the default, and output-step,
# as `sea`), ROUNDS interleaved rounds, and the wall-clock scaling from one to two threads (same
# study: the numbers are identical, only the time differs). Prints the damage difference of the
# two steppings on the same seeds (issue 23.1: within 1e-4). Not run by CI.
# Usage: bench/fatigue/records-per-minute.sh [SEEDS] [ROUNDS]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
SEEDS="${1:-16}"
ROUNDS="${2:-3}"
cargo build --release --quiet -p tlp-surge-cli
mkdir -p target/fatigue-bench
CASE=target/fatigue-bench/mit-dt0.1.toml
sed -e 's/^dt_s = 0.25 .*/dt_s = 0.1/' cases/mit-nrel-5mw-tlp.toml > "$CASE"
grep -q '^dt_s = 0.1$' "$CASE"
# CPU time (user + system) of the whole process, from bash's `time` (getrusage of the child);
# the CLI's own records_per_core_minute is the process's CPU time too (getrusage of itself).
TIMEFORMAT="%U %S %R"
run() { # THREADS STEPPING TAG
  { time target/release/tlp-surge fatigue --case "$CASE" --hs 6 --tp 10 --duration 10800 \
      --seeds "$SEEDS" --threads "$1" --stepping "$2" --json > "target/fatigue-bench/$3.json" ; } 2>&1
}
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$ROUNDS"); do
  read -r ud sd wd < <(run 1 double-step double)
  read -r uo so wo < <(run 1 output-step output)
  echo "round $r (load $(cut -d' ' -f1 /proc/loadavg)): double-step $(python3 -c "print(round($SEEDS*60/($ud+$sd)))") records per CPU-minute, output-step $(python3 -c "print(round($SEEDS*60/($uo+$so)))"): ratio $(python3 -c "print(f'{($uo+$so)/($ud+$sd):.2f}')")"
done
read -r u1 s1 w1 < <(run 1 double-step threads-1)
read -r u2 s2 w2 < <(run 2 double-step threads-2)
python3 - "$u1" "$s1" "$w1" "$u2" "$s2" "$w2" "$SEEDS" <<'PY'
import json, sys
u1, s1, w1, u2, s2, w2 = map(float, sys.argv[1:7]); seeds = int(sys.argv[7])
d = "target/fatigue-bench/"
one, two = json.load(open(d + "threads-1.json")), json.load(open(d + "threads-2.json"))
fast, ref = json.load(open(d + "double.json")), json.load(open(d + "output.json"))
assert one["sea_states"] == two["sea_states"] and one["annual_damage"] == two["annual_damage"]
print(f"{seeds} records of 10800 s at 0.1 s (108,000 samples each)")
print(f"1 thread : {seeds * 60 / (u1 + s1):.0f} records per CPU-minute (CPU {u1 + s1:.2f} s, "
      f"wall {w1:.2f} s; the CLI's records_per_core_minute {one['records_per_core_minute']:.0f})")
print(f"2 threads: {seeds * 60 / (u2 + s2):.0f} records per CPU-minute (CPU {u2 + s2:.2f} s, "
      f"wall {w2:.2f} s): wall-clock speed-up {w1 / w2:.2f}x")
print("results identical for 1 and 2 threads:", one["sea_states"] == two["sea_states"])
worst = max(abs(a["damage"] / b["damage"] - 1)
            for sa, sb in zip(fast["sea_states"], ref["sea_states"])
            for a, b in zip(sa["seeds"], sb["seeds"]))
print(f"double-step against output-step: worst per-record damage difference {worst:.2e}, "
      f"annual damage {fast['annual_damage'] / ref['annual_damage'] - 1:+.2e}")
PY
