#!/usr/bin/env bash
# Sets up (quietly; the log is shown on failure), builds, checks the command line, runs the test suite, then the
# verification and fast soils suites again under AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh,
# build-sanitize/; SKIP_SANITIZE=1 skips it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
export BUILD_DIR="$build_dir"
log="$(mktemp -t soildem-setup.XXXXXX.log)"
# lammps, liggghts: the peers the export tests (ctest lammps_export, liggghts_export) run the exported decks in; test
# dependencies only
if ! EXTRA_PACKAGES="${EXTRA_PACKAGES-lammps liggghts}" "$root/scripts/setup.sh" >"$log" 2>&1; then
  cat "$log" >&2
  echo "test: scripts/setup.sh failed (log above)" >&2
  exit 1
fi
rm -f "$log"
cmake --build "$build_dir" -j"${JOBS:-$(nproc 2>/dev/null || echo 2)}"
"$root/scripts/cli_smoke.sh" "$build_dir/soildem"
ctest --test-dir "$build_dir" --output-on-failure
if [[ "${SKIP_SANITIZE:-0}" != 1 ]]; then
  SANITIZE_DIR="${SANITIZE_DIR:-$root/build-sanitize}" "$root/scripts/sanitize.sh"
fi
