#!/usr/bin/env bash
# Makes the example inputs of the README's fatigue commands from one `tlp-surge sea` run of the
# MIT/NREL case (seed 7), so that every number in them comes from the tool and this script:
#   stress.csv       t_s, sigma [MPa]: the tendon stress T / A (A = EA / E = 1.5e9 / 2.1e11 m^2,
#                    the case's [fatigue] section) over 1200 s after the run's start-up window
#   stress-psd.csv   omega [rad/s], S [MPa^2 s/rad]: the one-sided PSD of the tendon stress from
#                    the run's response_spectra.csv, averaged over blocks of 8 bins
#                    (m0 = integral of S d omega is kept)
# scatter.csv is written by hand (see its header): it is an ILLUSTRATIVE coarse scatter diagram,
# not a site's data.
# Usage: examples/data/make-example-data.sh [path/to/tlp-surge]   (default: cargo run --release)
set -euo pipefail
bin=${1:+$(realpath "$1")}
cd "$(dirname "$0")"
run=$(mktemp -d)
trap 'rm -rf "$run"' EXIT
if [ -z "$bin" ]; then
  cargo run --release --quiet -- sea --case ../../cases/mit-nrel-5mw-tlp.toml --phase-seed 7 --out "$run/sea" >/dev/null
else
  "$bin" sea --case ../../cases/mit-nrel-5mw-tlp.toml --phase-seed 7 --out "$run/sea" >/dev/null
fi
area=$(awk 'BEGIN { printf "%.17g", 1.5e9 / 2.1e11 }')
{
  echo "# Tendon stress [MPa] of the MIT/NREL TLP (surge model, set-down tendons), JONSWAP Hs 6 m, Tp 10 s,"
  echo "# seed 7, t = 1200..2400 s; made by examples/data/make-example-data.sh (sigma = T / $area m^2)"
  echo "t_s,sigma"
  awk -F, -v a="$area" 'NR > 1 && $1 >= 1200 && $1 < 2400 { printf "%s,%.10e\n", $1, $7 / a / 1e6 }' "$run/sea/records.csv"
} > stress.csv
{
  echo "# One-sided PSD of the tendon stress [MPa^2 s/rad] of the same run, 8-bin block averages;"
  echo "# made by examples/data/make-example-data.sh"
  echo "omega_rad_s,s_mpa2_s_rad"
  awk -F, -v a="$area" 'NR > 1 { w += $1; s += $3 / (a * 1e6)^2; n++; if (n == 8) { printf "%.10e,%.10e\n", w / n, s / n; w = 0; s = 0; n = 0 } }' "$run/sea/response_spectra.csv"
} > stress-psd.csv
echo "wrote examples/data/stress.csv ($(($(wc -l < stress.csv) - 3)) samples), examples/data/stress-psd.csv ($(($(wc -l < stress-psd.csv) - 3)) bins)"
