#!/usr/bin/env bash
# soildem against LAMMPS and LIGGGHTS on the identical case, one core each: the packing of soildem's
# lifted-cylinder fill (soildem repose --dump-fill), at rest in the 50 mm cylinder on the floor z = 0, under
# gravity, for the same number of steps at soildem's time step. soildem times its own benchmark part
# (--benchmark-steps, after its fill); LAMMPS and LIGGGHTS report "Loop time" for `run N` on the packing
# read from a data file. Figure: particle-steps per second = particles x steps / loop wall time,
# the median of REPS runs (the machine is shared: the load average is recorded around every run).
#
# The peers' decks (scripts/bench/peers/*.in) say which of their models is the closest to soildem's
# HSD-mindlin + rolling C, and where they differ. soildem's HSD-mindlin-JKR (the target model) is timed
# for its own figure: Debian's LAMMPS JKR aborts with a neighbour-history overflow on this packing.
#
# usage: scripts/bench/peer_benchmark.sh [--report-only]   (--report-only: rebuild the table from results/peer/)
#   env: SOILDEM (binary, default build/soildem), STEPS (default 20000), REPS (default 3), WORK (scratch dir),
#        SKIP_THREADS=1 (no two-thread runs)
# Output: the table on stdout and in scripts/bench/results/peer_benchmark.md, the raw runs in
# scripts/bench/results/peer/ (JSON and log excerpts). Written for soildem.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="${SOILDEM:-$root/build/soildem}"
steps="${STEPS:-20000}"
reps="${REPS:-3}"
work="${WORK:-$(mktemp -d /tmp/soildem_peer.XXXXXX)}"
raw="$here/results/peer"
table="$here/results/peer_benchmark.md"
mkdir -p "$raw" "$work"
export OMP_NUM_THREADS=1  # LAMMPS / LIGGGHTS are serial builds run without mpirun; soildem gets --threads

load() { cut -d' ' -f1-3 /proc/loadavg; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
rss_mb() { awk -F': ' '/Maximum resident set size/ {printf "%.0f", $2/1024}' "$1"; }

# ---- soildem: label|combo and flags ----------------------------------------------------------------------
# the reference (first) case's packing and dt feed the peers. A label ending in @scalar or @avx2 runs that pair
# loop (SOILDEM_PAIR_LOOP); without, the process's choice (the widest this CPU has, for a model with a kernel)
cases=(
    "HSD-mindlin-linear+C|--combo HSD-mindlin-linear --rolling C --rolling-friction 0.1"
    "HSD-mindlin-none+C|--combo HSD-mindlin-none --rolling C --rolling-friction 0.1"
    "HSD-mindlin-none+A|--combo HSD-mindlin-none --rolling A --rolling-friction 0.1"
    "HSD-coulomb-linear|--combo HSD-coulomb-linear"
    "HSD-coulomb-linear@avx2|--combo HSD-coulomb-linear"
    "HSD-coulomb-linear@scalar|--combo HSD-coulomb-linear"
    "LSD-coulomb-linear|--combo LSD-coulomb-linear"
    "LSD-coulomb-linear@scalar|--combo LSD-coulomb-linear"
    "HSD-linear-linear+C|--combo HSD-linear-linear --rolling C --rolling-friction 0.1"
    "HSD-linear-linear+C@scalar|--combo HSD-linear-linear --rolling C --rolling-friction 0.1"
    "HSD-mindlin-JKR|--combo HSD-mindlin-JKR"
    "HSD-mindlin-JKR+C|--combo HSD-mindlin-JKR --rolling C --rolling-friction 0.1"
)

cpu_s() { awk -F': ' '/User time|System time/ {t += $2} END {printf "%.3f", t}' "$1"; }

# one soildem run: label flags threads rep [steps] -> a line in $raw/soildem.tsv (steps = $steps) or
# $raw/soildem_fill.tsv (steps = 1: the fill alone, whose CPU time is subtracted for the CPU-time figure;
# the fill is deterministic, so it costs the same CPU in every run of a case)
soildem_run() {
    local label="$1" flags="$2" threads="$3" rep="$4" n="${5:-$steps}"
    local tag="${label//+/_}.t$threads.r$rep.s$n" l0 out="$raw/soildem.tsv" loop=""
    [[ "$label" == *@* ]] && loop="${label##*@}"
    [ "$n" = "$steps" ] || out="$raw/soildem_fill.tsv"
    l0=$(load)
    # shellcheck disable=SC2086
    SOILDEM_PAIR_LOOP="$loop" /usr/bin/time -v -o "$work/$tag.time" "$bin" repose $flags --threads "$threads" --benchmark-steps "$n" \
        --dump-fill "$work/$tag.fill" --json --quiet > "$work/soildem.$tag.json"
    [ "$n" = "$steps" ] && cp "$work/soildem.$tag.json" "$raw/soildem.$tag.json"
    jq -r --arg lab "$label" --arg t "$threads" --arg l0 "$l0" --arg l1 "$(load)" --arg rss "$(rss_mb "$work/$tag.time")" \
        --arg cpu "$(cpu_s "$work/$tag.time")" --arg rep "$rep" \
        '[$lab, $t, .particles_inserted, .dt_s, .benchmark_wall_time_s, .benchmark_particle_steps_per_s, $rss, $l0, $l1, $cpu, $rep, (.pair_loop // "scalar")] | @tsv' \
        "$work/soildem.$tag.json" >> "$out"
    tail -1 "$out" >&2
}

# ---- peers on the reference packing -----------------------------------------------------------------------
# code rep [steps] -> a line in $raw/peers.tsv (or peers_startup.tsv for 1 step):
#   code atoms_start atoms_end loop_s psteps rss load0 load1 cpu_s
peer_run() {
    local code="$1" rep="$2" n="${3:-$steps}" l0 log exe deck data extra=() out="$raw/peers.tsv"
    [ "$n" = "$steps" ] || out="$raw/peers_startup.tsv"
    case "$code" in
        LAMMPS) exe=lmp; deck="$here/peers/lammps_granular.in"; data="$work/lammps.data" ;;
        LIGGGHTS) exe=liggghts; deck="$here/peers/liggghts_gran.in"; data="$work/liggghts.data" ;;
        LIGGGHTS-cdt) exe=liggghts; deck="$here/peers/liggghts_gran.in"; data="$work/liggghts.data"; extra=(-var rolling cdt) ;;
    esac
    log="$work/$code.r$rep.s$n.log"
    l0=$(load)
    /usr/bin/time -v -o "$work/$code.r$rep.s$n.time" "$exe" -in "$deck" -var data "$data" -var dt "$dt" -var steps "$n" \
        "${extra[@]}" -log "$log" -screen none
    local loop atoms_end
    loop=$(awk '/^Loop time of/ {print $4}' "$log")
    atoms_end=$(awk '/^Loop time of/ {for (i = 1; i <= NF; ++i) if ($i == "with") print $(i+1)}' "$log")
    [ "$n" = "$steps" ] && { grep -E "^Loop time|CPU use|Neighbor list builds|Dangerous builds|^ *$steps +[0-9]+ " "$log" > "$raw/$code.r$rep.log.txt" || true; }
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$code" "$n_ref" "$atoms_end" "$loop" \
        "$(python3 -c "print($atoms_end * $n / $loop)")" "$(rss_mb "$work/$code.r$rep.s$n.time")" "$l0" "$(load)" \
        "$(cpu_s "$work/$code.r$rep.s$n.time")" >> "$out"
    tail -1 "$out" >&2
}
peers=(LAMMPS LIGGGHTS LIGGGHTS-cdt)

# ---- runs: the reference case first (its packing and dt feed the peers), then REPS rounds of every case
# and every peer, interleaved so a burst of load hits all alike -------------------------------------------------
ref="${cases[0]%%|*}"
ref_tag="${ref//+/_}.t1.r1.s$steps"
if [ "${1:-}" != "--report-only" ]; then
rm -f "$raw"/*.tsv "$raw"/*.json "$raw"/*.log.txt
echo "== $steps steps, $reps runs each, scratch $work" >&2
soildem_run "$ref" "${cases[0]#*|}" 1 1
ref_tag="${ref//+/_}.t1.r1.s$steps"
dt=$(jq -r .dt_s "$raw/soildem.$ref_tag.json")
n_ref=$(jq -r .particles_inserted "$raw/soildem.$ref_tag.json")
cp "$work/$ref_tag.fill" "$raw/packing.txt"
python3 "$here/peers/fill_to_data.py" "$work/$ref_tag.fill" "$work/lammps.data" --types 1 >/dev/null
python3 "$here/peers/fill_to_data.py" "$work/$ref_tag.fill" "$work/liggghts.data" --types 2 >/dev/null
echo "== peers on the $ref packing ($n_ref particles), dt = $dt s" >&2
for rep in $(seq 1 "$reps"); do
    for c in "${cases[@]}"; do
        [ "$rep" = 1 ] && [ "${c%%|*}" = "$ref" ] && continue
        soildem_run "${c%%|*}" "${c#*|}" 1 "$rep"
    done
    for code in "${peers[@]}"; do peer_run "$code" "$rep"; done
done
echo "== fill-only / start-up runs (for the CPU-time figure)" >&2
for c in "${cases[@]}"; do soildem_run "${c%%|*}" "${c#*|}" 1 1 1; done
for code in "${peers[@]}"; do peer_run "$code" 1 1; done

# ---- soildem, two threads, once (and once more with OMP_WAIT_POLICY=passive) ----------------------------------
if [ -z "${SKIP_THREADS:-}" ]; then
echo "== soildem --threads 2" >&2
soildem_run "$ref" "${cases[0]#*|}" 2 1
OMP_WAIT_POLICY=passive soildem_run "$ref" "${cases[0]#*|}" 2 passive
fi
fi
dt=$(jq -r .dt_s "$raw/soildem.$ref_tag.json")
n_ref=$(jq -r .particles_inserted "$raw/soildem.$ref_tag.json")

# ---- table ---------------------------------------------------------------------------------------------------
med_s() { awk -F'\t' -v l="$1" -v t="$2" '$1 == l && $2 == t && $11 != "passive" {print $6}' "$raw/soildem.tsv" | median; }
med_p() { awk -F'\t' -v c="$1" '$1 == c {print $5}' "$raw/peers.tsv" | median; }
# CPU-time figure: particles x steps / (CPU time of the run - CPU time of the fill-only / 1-step run)
cpu_s_rate() {
    local fill
    fill=$(awk -F'\t' -v l="$1" '$1 == l && $2 == 1 {print $10; exit}' "$raw/soildem_fill.tsv")
    awk -F'\t' -v l="$1" -v f="$fill" -v n="$steps" '$1 == l && $2 == 1 {print $3 * n / ($10 - f)}' "$raw/soildem.tsv" | median
}
cpu_p_rate() {
    local start
    start=$(awk -F'\t' -v c="$1" '$1 == c {print $9; exit}' "$raw/peers_startup.tsv")
    awk -F'\t' -v c="$1" -v f="$start" -v n="$steps" '$1 == c {print $3 * n / ($9 - f)}' "$raw/peers.tsv" | median
}
span() { sort -g | awk 'NR==1{a=$1} {b=$1} END {printf "%.2fe6 - %.2fe6", a/1e6, b/1e6}'; }
lammps=$(med_p LAMMPS); liggghts=$(med_p LIGGGHTS); liggghts_cdt=$(med_p LIGGGHTS-cdt)
lammps_c=$(cpu_p_rate LAMMPS); liggghts_c=$(cpu_p_rate LIGGGHTS); liggghts_cdt_c=$(cpu_p_rate LIGGGHTS-cdt)
fmt() { python3 -c "print(f'{$1/1e6:.2f}e6')"; }
ratio() { python3 -c "print(f'{$1/$2:.2f}')"; }
{
    echo "# Peer benchmark: soildem vs LAMMPS vs LIGGGHTS, one core"
    echo
    echo "$(date -u +%Y-%m-%dT%H:%MZ), $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc --all) cores, shared machine."
    echo "soildem $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet -- repose contact_laws || echo ' + uncommitted changes in repose/ contact_laws/'),"
    echo "soildem binary: $bin ($(date -u -r "$bin" +%Y-%m-%dT%H:%MZ))."
    echo "LAMMPS $(lmp -h | sed -n "s/^Large-scale Atomic.*Simulator - //p" | head -1) (Debian lmp), $(cd "$work" && liggghts -h -log none 2>&1 | sed -n "s/^LIGGGHTS (Version \([^,]*\),.*/LIGGGHTS \1/p" | head -1)."
    echo "Case: soildem's fill packing in the 50 mm cylinder on z = 0, gravity, $steps steps at dt = $dt s"
    echo "(LSD: soildem's own dt for that model). Each soildem model fills its own packing (counts differ);"
    echo "the peers run the $ref packing ($n_ref particles)."
    echo
    echo "- wall: particles x steps / loop wall time (soildem benchmark_particle_steps_per_s, LAMMPS/LIGGGHTS"
    echo "  'Loop time'), median of $reps runs, ratio = soildem / peer."
    echo "- CPU: particles x steps / (process CPU time - CPU time of the same run with 1 step), median of $reps:"
    echo "  less sensitive to the shared machine's load (all runs in results/peer/*.tsv)."
    echo
    echo "| code / model (pair loop) | particles | wall: median p-steps/s | wall: min - max | / LAMMPS | / LIGGGHTS epsd2 | / LIGGGHTS cdt | CPU: median p-steps/s | CPU / LAMMPS | CPU / LIGGGHTS epsd2 | CPU / LIGGGHTS cdt | peak RSS [MB] |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
    for c in "${cases[@]}"; do
        l="${c%%|*}"
        m=$(med_s "$l" 1)
        range=$(awk -F'\t' -v l="$l" '$1 == l && $2 == 1 {print $6}' "$raw/soildem.tsv" | span)
        n=$(awk -F'\t' -v l="$l" '$1 == l && $2 == 1 {print $3; exit}' "$raw/soildem.tsv")
        rss=$(awk -F'\t' -v l="$l" '$1 == l && $2 == 1 {print $7}' "$raw/soildem.tsv" | median)
        mc=$(cpu_s_rate "$l")
        used=$(awk -F'\t' -v l="$l" '$1 == l && $2 == 1 {print $12; exit}' "$raw/soildem.tsv")
        echo "| soildem ${l%@*} ($used) | $n | $(fmt "$m") | $range | $(ratio "$m" "$lammps") | $(ratio "$m" "$liggghts") | $(ratio "$m" "$liggghts_cdt") | $(fmt "$mc") | $(ratio "$mc" "$lammps_c") | $(ratio "$mc" "$liggghts_c") | $(ratio "$mc" "$liggghts_cdt_c") | $rss |"
    done
    for code in "${peers[@]}"; do
        m=$(med_p "$code")
        range=$(awk -F'\t' -v c="$code" '$1 == c {print $5}' "$raw/peers.tsv" | span)
        n=$(awk -F'\t' -v c="$code" '$1 == c {print $2 " -> " $3; exit}' "$raw/peers.tsv")
        rss=$(awk -F'\t' -v c="$code" '$1 == c {print $6}' "$raw/peers.tsv" | median)
        echo "| $code | $n | $(fmt "$m") | $range | | | | $(fmt "$(cpu_p_rate "$code")") | | | | $rss |"
    done
    echo
    one=$(med_s "$ref" 1)
    two=$(awk -F'\t' '$2 == 2 && $11 == 1 {print $6}' "$raw/soildem.tsv")
    twop=$(awk -F'\t' '$2 == 2 && $11 == "passive" {print $6}' "$raw/soildem.tsv")
    echo "soildem $ref --threads 2 (one run): $(fmt "$two") particle-steps/s, speed-up $(ratio "$two" "$one") over the"
    echo "one-thread median; with OMP_WAIT_POLICY=passive: $(fmt "$twop"), speed-up $(ratio "$twop" "$one")."
    echo
    echo "Models (all: E = 1.4 MPa, nu = 0.35, density 2650, restitution 0.5, friction 0.75 particle-particle,"
    echo "0.6 particle-wall, rolling friction 0.1 where rolling is on; decks in scripts/bench/peers/):"
    echo
    echo "- soildem X-Y-Z: normal-tangential-cohesion laws; 'linear' cohesion = linear adhesion (k_a 0.002, delta_a 0.25 mm),"
    echo "  'none' = no cohesion (the peers have none); +C = rolling type C (elastic-plastic spring, Ai et al.),"
    echo "  +A = rolling type A (constant moment). Walls: steel (E 200 GPa), cylinder 60 mm tall, base disk 130 mm."
    echo "- LAMMPS: pair_style granular, hertz/material 1.4e6 e=0.5 0.35, damping tsuji, tangential mindlin NULL"
    echo "  x_gamma_t 1.0 mu 0.75, rolling sds k 6.5 N/m gamma 0.1 N s/m mu_r 0.1; fix wall/gran granular, same law"
    echo "  with E 2.8 MPa (wall/gran mixes the particle's E with itself: 2E gives the rigid-wall E*), mu 0.6,"
    echo "  zplane 0 + zcylinder 0.025 (unbounded)."
    echo "- LIGGGHTS: pair_style gran model hertz tangential history rolling_friction epsd2 (or cdt), soft_particles"
    echo "  + hard_particles yes, wall type 2 (E 200 GPa, nu 0.3), primitive zplane 0 + zcylinder 0.025. LIGGGHTS warns"
    echo "  that hertz/history/epsd2 is not in its compiled whitelist (generic kernel, 'up to 20%' slower); cdt is."
    echo "- The peers start from the packing at rest with no contact history (the first steps re-equilibrate);"
    echo "  soildem's timed steps continue its settled state."
    echo
    echo "Load average (1/5/15 min) at the start of each run:"
    echo
    echo "| run | load before | load after |"
    echo "|---|---|---|"
    awk -F'\t' '{print "| soildem " $1 " threads " $2 " run " $11 " | " $8 " | " $9 " |"}' "$raw/soildem.tsv"
    awk -F'\t' '{print "| " $1 " | " $7 " | " $8 " |"}' "$raw/peers.tsv"
} > "$table"
cat "$table"
