#!/usr/bin/env bash
# CPU time of the planar `modes`, the 300-frequency `rao` and the 3-hour planar record of this
# tree's release binary, and of an older binary in the same interleaved run (bench/planar/
# compare.py documents the figures). Not run by CI.
# Usage: bench/planar/compare.sh [OLD_BINARY] [compare.py options...]
#   e.g. git worktree add /tmp/old HEAD~1 && (cd /tmp/old && cargo build --release -p tlp-surge-cli)
#        bench/planar/compare.sh /tmp/old/target/release/tlp-surge
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
cargo build --release --quiet -p tlp-surge-cli
NEW=target/release/tlp-surge
if [ $# -ge 1 ] && [ "${1#-}" = "$1" ]; then
  OLD="$1"; shift
  exec python3 bench/planar/compare.py "$@" "$NEW" "$OLD"
fi
exec python3 bench/planar/compare.py "$@" "$NEW"
