#!/usr/bin/env bash
# Instructions per pair-step of the engine, counted by callgrind (independent of the machine's load, so two
# builds can be compared on a busy machine): the reduced packing (25 x 30 mm cylinder, ~100 spheres) at rest
# after its fill, timed for 1000 and for 3000 benchmark steps; the difference is 2000 steps of the packing at
# rest, divided by steps and neighbour pairs. Includes the per-particle work (integration, walls, list checks).
# Usage: scripts/bench/callgrind_pair_cost.sh [path/to/soildem] [combination] [rolling]
#        (default build/soildem HSD-mindlin-linear C). SOILDEM_PAIR_LOOP=scalar|avx2 chooses the pair loop (valgrind
#        hides AVX-512 from the program, so the default under callgrind is avx2 where the model has a kernel).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
soildem="${1:-$root/build/soildem}"
combo="${2:-HSD-mindlin-linear}"
rolling="${3:-C}"
command -v valgrind > /dev/null || { echo "callgrind_pair_cost: valgrind not found (apt-get install valgrind)" >&2; exit 1; }
export OMP_WAIT_POLICY=passive  # soildem would otherwise re-execute itself, which valgrind does not follow
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
declare -A ir
for n in 1000 3000; do
  cat > "$tmp/c$n.json" <<JSON
{"combo": "$combo", "rolling": "$rolling", "all_contacts": {"rolling_friction": 0.2},
 "geometry": {"cylinder_diameter": 0.025, "cylinder_height": 0.03, "base_diameter": 0.065},
 "protocol": {"fill_height": 0.03, "lift_max_height": 0.06}, "numerics": {"progress": false, "benchmark_steps": $n}}
JSON
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$n" --collect-atstart=no --toggle-collect='*Engine*::step*' \
    "$soildem" repose --config "$tmp/c$n.json" --json --quiet > "$tmp/r$n.json" 2> "$tmp/e$n.txt"
  ir[$n]=$(awk '/Collected/ {print $4}' "$tmp/e$n.txt")
done
python3 - "$tmp/r3000.json" "${ir[1000]}" "${ir[3000]}" "$combo" "$rolling" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
d = int(sys.argv[3]) - int(sys.argv[2])
print("%s + rolling %s, pair loop %s: %d particles, %d neighbour pairs; %d instructions per step, %.0f per pair-step"
      % (sys.argv[4], sys.argv[5], r.get("pair_loop", "scalar"), r["particles_inserted"], r["neighbour_pairs"], d / 2000,
         d / 2000 / r["neighbour_pairs"]))
PY
