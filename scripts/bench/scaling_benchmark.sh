#!/usr/bin/env bash
# soildem particle-steps per second against the particle count (about 10^3 to 10^6): the fixed benchmark case
# of `soildem repose` (fill, settle, then time N steps of the packing in the static cylinder), one thread (and
# two on the sizes in THREADS2_SIZES), in a geometrically scaled-up lifted-cylinder test. Every length of the
# test but the particle diameter (cylinder_diameter, cylinder_height, base_diameter, fill_height) is multiplied
# by f = (N/671)^(1/3), 671 being the lattice fill's spheres in the paper's cylinder. The packing is generated
# directly (protocol.fill = lattice: a jittered simple cubic lattice, solid fraction ~0.53, placed at once;
# the poured fill inserts at a cost growing as N^2: 10^5 through it took 44 min), then settles for at most
# FILL_SETTLE_S simulated seconds (each of the fill's two settles), so the timed steps run on a packing that is
# still slumping slightly - the contact count is reported beside the rate.
# The number of timed steps is chosen so the timed part takes ~TARGET_S seconds.
# Peak memory (maximum resident set, whole run including the fill) from /usr/bin/time -v.
#
# usage: scripts/bench/scaling_benchmark.sh [--report-only]
#   env: SOILDEM (binary, default build/soildem), SIZES (default "1000 10000 100000 1000000"), COMBO, ROLLING_ARGS,
#        RATE_GUESS (expected particle-steps/s, sizes the timed part; default 4e6), TARGET_S (default 20),
#        FILL_SETTLE_S (default 0.02), THREADS2_SIZES (default "100000 1000000": also timed on 2 threads)
# Raw outputs: scripts/bench/results/scaling/N<size>[.t2].{json,time,config.json}; the table is rebuilt from all
# raw outputs present, so the sizes may be run separately.
# Written for soildem.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="${SOILDEM:-$root/build/soildem}"
sizes="${SIZES:-1000 10000 100000 1000000}"
combo="${COMBO:-HSD-mindlin-linear}"
rolling_args="${ROLLING_ARGS:---rolling C --rolling-friction 0.1}"
rate_guess="${RATE_GUESS:-4e6}"
target_s="${TARGET_S:-20}"
fill_settle="${FILL_SETTLE_S:-0.02}"
threads2_sizes="${THREADS2_SIZES:-100000 1000000}"
raw="$here/results/scaling"
table="$here/results/scaling_benchmark.md"
mkdir -p "$raw"
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (apt-get install time)" >&2; exit 1; }
export OMP_WAIT_POLICY=passive

run_size() {
    local n="$1" threads="$2"
    local f name="N$n"
    [ "$threads" = 1 ] || name="N$n.t$threads"
    f=$(python3 -c "print(($n/671.0)**(1/3))")
    python3 - "$f" "$fill_settle" > "$raw/$name.config.json" <<'EOF'
import json, sys
f, settle = float(sys.argv[1]), float(sys.argv[2])
print(json.dumps({
    "comment": f"scaling benchmark: base case geometry x {f:.4f}, lattice fill",
    "geometry": {"cylinder_diameter": 0.050 * f, "cylinder_height": 0.060 * f, "base_diameter": 0.130 * f},
    "protocol": {"fill": "lattice", "fill_height": 0.060 * f, "settle_min_time": min(0.05, settle / 2),
                 "fill_settle_max_time": settle},
}, indent=1))
EOF
    local steps
    steps=$(python3 -c "print(max(50, int(round($target_s * $rate_guess / $n, -1))))")
    echo "== N ~ $n, $threads thread(s): f = $f, $steps timed steps, load $(cut -d' ' -f1-3 /proc/loadavg)" >&2
    local load0
    load0=$(cut -d' ' -f1-3 /proc/loadavg)
    # shellcheck disable=SC2086
    /usr/bin/time -v -o "$raw/$name.time" "$bin" repose --combo "$combo" $rolling_args --config "$raw/$name.config.json" \
        --threads "$threads" --benchmark-steps "$steps" --json --quiet --no-png > "$raw/$name.json.tmp"
    jq --arg l0 "$load0" --arg l1 "$(cut -d' ' -f1-3 /proc/loadavg)" --arg f "$f" --arg target "$n" --arg steps "$steps" \
        '. + {benchmark_steps: ($steps|tonumber), load_before: $l0, load_after: $l1, scale_factor: ($f|tonumber), target_particles: ($target|tonumber)}' \
        "$raw/$name.json.tmp" > "$raw/$name.json"
    rm -f "$raw/$name.json.tmp"
}

if [ "${1:-}" != "--report-only" ]; then
    rm -f "$raw"/N*  # one table from one run of this script
    for n in $sizes; do
        run_size "$n" 1
        case " $threads2_sizes " in *" $n "*) run_size "$n" 2 ;; esac
    done
fi

{
    echo "# soildem scaling benchmark"
    echo
    echo "$combo $rolling_args, the fixed benchmark case (a lattice-generated packing, settled for at most"
    echo "$fill_settle s twice, then timed in the static cylinder) in the lifted-cylinder test scaled by"
    echo "f = (N/671)^(1/3) in every length but the particle diameter (5 mm)."
    echo "Machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, shared (load average 1/5/15 min"
    echo "before and after each run below). soildem binary $bin, built $(date -u -r "$bin" +%Y-%m-%dT%H:%MZ)"
    echo "(HEAD now $(git -C "$root" rev-parse --short HEAD)); runs finished $(ls -l --time-style=+%H:%MZ "$raw"/N*.time | awk '{printf "%s ", $6}')."
    echo
    echo "CPU share = process CPU time / wall time of the whole run (/usr/bin/time): below 100 % the shared machine"
    echo "took the rest, and the wall-clock rate is low by about that factor."
    echo
    echo "| target N | threads | f | particles | pairs / particle | contacts / particle | dt [s] | timed steps | timed wall [s] | particle-steps/s | peak RSS [MB] | RSS / particle [kB] | whole run [s] | CPU share of the run | load before / after |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    for j in $(ls "$raw"/N*.json 2>/dev/null | grep -v config | sort -V); do
        b="${j%.json}"
        rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$b.time")
        wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$b.time")
        share=$(sed -n 's/.*Percent of CPU this job got: //p' "$b.time")
        jq -r --arg rss "$rss" --arg wall "$wall" --arg share "$share" \
            '"| \(.target_particles) | \(.threads) | \(.scale_factor*1000|round/1000) | \(.particles_inserted) | \(.neighbour_pairs/.particles_inserted*100|round/100) | \(.contacts/.particles_inserted*100|round/100) | \(.dt_s*1e8|round/1e8) | \(.benchmark_steps) | \(.benchmark_wall_time_s*100|round/100) | \(.benchmark_particle_steps_per_s/1e4|round/100)e6 | \(($rss|tonumber)/1024|round) | \(($rss|tonumber)/.particles_inserted*100|round/100) | \($wall) | \($share) | \(.load_before) / \(.load_after) |"' "$j"
    done
} > "$table"
cat "$table"
# the same rows for programs: every raw run with its timing, in one JSON array
jq -s '[.[] | select(.target_particles != null)]' $(ls "$raw"/N*.json | grep -v config | sort -V) > "${table%.md}.json"
