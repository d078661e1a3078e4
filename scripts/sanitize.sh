#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer over the verification suites and the fast soils suites (the ones
# that simulate no repose test), built at -O1 into build-sanitize/ with the repose protocols compiled for one
# model only (they are not what these suites exercise; the two-body driver keeps all 141 models). Any finding
# (a leak, an out-of-bounds access, a signed overflow, a misaligned or null access, ...) fails its suite.
#   scripts/sanitize.sh            (environment: SANITIZE_DIR=build-sanitize, JOBS=nproc)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="${SANITIZE_DIR:-$root/build-sanitize}"
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
fast_soils=(matching recommend claims compare table1_rows diagnose_screen)

cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Sanitize -DSOILDEM_SANITIZE=ON \
      -DSOILDEM_ONLY_MODELS=LSD-coulomb-constant-none >/dev/null
suites=$(sed -n '/set(SOILDEM_VERIFICATION_SUITES/,/)/p' "$root/verification/tests/CMakeLists.txt" | sed '1d;s/)//' | xargs)
targets=()
for s in $suites; do targets+=("verify_$s"); done
for s in "${fast_soils[@]}"; do targets+=("test_$s"); done
cmake --build "$dir" -j"$jobs" --target "${targets[@]}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
names=$(printf '|%s' "${fast_soils[@]}")
ctest --test-dir "$dir" --output-on-failure -L verification
ctest --test-dir "$dir" --output-on-failure -R "^soils_(${names:1})\$"
echo "sanitize: ${#targets[@]} suites clean under ASan + UBSan"
