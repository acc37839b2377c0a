#!/usr/bin/env bash
# Renders the paper report in headless Chromium and saves a screenshot, to check that index.html
# shows as a person would see it (figures load, tables lay out). Not part of CI.
#
#   scripts/check-report.sh [REPORT_DIR] [SCREENSHOT.png]
#
# Builds the report with `tlp-surge paper` when REPORT_DIR does not exist; installs Debian's
# chromium when it is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-target/report-check}
shot=${2:-target/report-check.png}
if [ ! -f "$dir/index.html" ]; then
  cargo run --release --quiet -- paper --out "$dir" --force
fi
if ! command -v chromium >/dev/null 2>&1; then
  apt-get install -y chromium >/dev/null || { apt-get update >/dev/null && apt-get install -y chromium >/dev/null; }
fi
abs() { case "$1" in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
shot=$(abs "$shot")
dir=$(abs "$dir")
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --hide-scrollbars --window-size=1200,4000 \
  --screenshot="$shot" "file://$dir/index.html" 2>/dev/null
python3 - "$shot" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
w, h = struct.unpack('>II', data[16:24])
print(f'screenshot {sys.argv[1]}: {w}x{h}, {len(data)} bytes')
assert len(data) > 50_000, 'screenshot looks blank'
PY
echo "report renders: look at $shot"
