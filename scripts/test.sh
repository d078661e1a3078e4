#!/usr/bin/env bash
# Sets up (quietly; the log is shown on failure), builds, checks the command line, and runs the test suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
export BUILD_DIR="$build_dir"
log="$(mktemp -t soildem-setup.XXXXXX.log)"
if ! "$root/scripts/setup.sh" >"$log" 2>&1; then
  cat "$log" >&2
  echo "test: scripts/setup.sh failed (log above)" >&2
  exit 1
fi
rm -f "$log"
cmake --build "$build_dir" -j"${JOBS:-$(nproc 2>/dev/null || echo 2)}"
"$root/scripts/cli_smoke.sh" "$build_dir/soildem"
ctest --test-dir "$build_dir" --output-on-failure
