#!/usr/bin/env bash
# soildem particle-steps per second against the particle count (about 10^3, 10^4, 10^5): the fixed benchmark
# case of `soildem repose` (fill, settle, then time N steps of the packing at rest in the static cylinder),
# one thread, in a geometrically scaled-up lifted-cylinder test. Every length of the test but the particle
# diameter (cylinder_diameter, cylinder_height, base_diameter, fill_height) is multiplied by
# f = (N/1000)^(1/3); the number of timed steps is chosen so the timed part takes ~10-30 s.
# Peak memory (maximum resident set, whole run including the fill) from /usr/bin/time -v.
#
# usage: scripts/bench/scaling_benchmark.sh [--report-only]
#   env: SOILDEM (binary, default build/soildem), SIZES (default "1000 10000 100000"), COMBO, ROLLING args,
#        RATE_GUESS (expected particle-steps/s, sizes the timed part; default 4e6), TARGET_S (default 20)
# Raw outputs: scripts/bench/results/scaling/N<size>.{json,time,config.json}; the table is rebuilt from all
# raw outputs present, so the sizes may be run separately (the 10^5 fill takes tens of minutes).
# Written for soildem.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="${SOILDEM:-$root/build/soildem}"
sizes="${SIZES:-1000 10000 100000}"
combo="${COMBO:-HSD-mindlin-linear}"
rolling_args="${ROLLING_ARGS:---rolling C --rolling-friction 0.1}"
rate_guess="${RATE_GUESS:-4e6}"
target_s="${TARGET_S:-20}"
raw="$here/results/scaling"
table="$here/results/scaling_benchmark.md"
mkdir -p "$raw"
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (apt-get install time)" >&2; exit 1; }

run_size() {
    local n="$1"
    local f
    f=$(python3 -c "print(($n/1000.0)**(1/3))")
    # base case 50 x 60 mm cylinder on a 130 mm disk, filled to 60 mm; the settle stages are capped at
    # 0.4 s simulated so the 10^5 fill ends in reasonable time (the benchmark then starts from a packing
    # close to rest; fill_settled in the JSON says whether it met the energy criterion)
    python3 - "$f" > "$raw/N$n.config.json" <<'EOF'
import json, sys
f = float(sys.argv[1])
print(json.dumps({
    "comment": f"scaling benchmark: base case geometry x {f:.4f}",
    "geometry": {"cylinder_diameter": 0.050 * f, "cylinder_height": 0.060 * f, "base_diameter": 0.130 * f},
    "protocol": {"fill_height": 0.060 * f, "settle_max_time": 0.4},
}, indent=1))
EOF
    # expected count ~ 861 f^3 (the base case's fill); steps so that count x steps / rate ~ target_s
    local steps
    steps=$(python3 -c "print(max(200, int(round($target_s * $rate_guess / (861 * $f**3), -2))))")
    echo "== N ~ $n: f = $f, $steps timed steps, load $(cut -d' ' -f1-3 /proc/loadavg)" >&2
    local load0
    load0=$(cut -d' ' -f1-3 /proc/loadavg)
    # shellcheck disable=SC2086
    /usr/bin/time -v -o "$raw/N$n.time" "$bin" repose --combo "$combo" $rolling_args --config "$raw/N$n.config.json" \
        --threads 1 --benchmark-steps "$steps" --json > "$raw/N$n.json.tmp"
    jq --arg l0 "$load0" --arg l1 "$(cut -d' ' -f1-3 /proc/loadavg)" --arg f "$f" --arg target "$n" --arg steps "$steps" \
        '. + {benchmark_steps: ($steps|tonumber), load_before: $l0, load_after: $l1, scale_factor: ($f|tonumber), target_particles: ($target|tonumber)}' \
        "$raw/N$n.json.tmp" > "$raw/N$n.json"
    rm -f "$raw/N$n.json.tmp"
}

if [ "${1:-}" != "--report-only" ]; then
    for n in $sizes; do run_size "$n"; done
fi

{
    echo "# soildem scaling benchmark (one thread)"
    echo
    echo "$combo $rolling_args, the fixed benchmark case (packing at rest in the static cylinder) in the"
    echo "lifted-cylinder test scaled by f = (N/1000)^(1/3) in every length but the particle diameter (5 mm)."
    echo "Machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, shared (load average 1/5/15 min"
    echo "before and after each run below). soildem binary $bin, built $(date -u -r "$bin" +%Y-%m-%dT%H:%MZ)"
    echo "(HEAD now $(git -C "$root" rev-parse --short HEAD)); runs finished $(ls -l --time-style=+%H:%MZ "$raw"/N*.time | awk '{printf "%s ", $6}')."
    echo
    echo "CPU share = process CPU time / wall time of the whole run (/usr/bin/time): below 100 % the shared machine"
    echo "took the rest, and the wall-clock rate is low by about that factor."
    echo
    echo "| target N | f | particles | dt [s] | timed steps | timed wall [s] | particle-steps/s | peak RSS [MB] | whole run [s] | CPU share of the run | fill settled | load before / after |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
    for j in $(ls "$raw"/N*.json 2>/dev/null | grep -v config | sort -V); do
        b="${j%.json}"
        rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$b.time")
        wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$b.time")
        share=$(sed -n 's/.*Percent of CPU this job got: //p' "$b.time")
        jq -r --arg rss "$rss" --arg wall "$wall" --arg share "$share" \
            '"| \(.target_particles) | \(.scale_factor*1000|round/1000) | \(.particles_inserted) | \(.dt_s*1e8|round/1e8) | \(.benchmark_steps) | \(.benchmark_wall_time_s*100|round/100) | \(.benchmark_particle_steps_per_s/1e4|round/100)e6 | \(($rss|tonumber)/1024|round) | \($wall) | \($share) | \(.fill_settled) | \(.load_before) / \(.load_after) |"' "$j"
    done
} > "$table"
cat "$table"
