#!/usr/bin/env bash
# The whole lifted-cylinder protocol side by side, one core each: soildem against LAMMPS (and LIGGGHTS when it
# is installed) on the identical case, and optionally against a baseline revision of soildem built here.
#
# The case: soildem's poured fill (HSD-mindlin-none + rolling C, one friction coefficient:
# peers/protocol_soildem.json), settled, dumped (repose --dump-fill) and read by the peers; then the lift at
# 0.1 m/s until the cylinder's bottom is 5 mm above the heap and the final settle for soildem's final-settle
# time, on the 130 mm base with soildem's floor. Timed: the lift + the final settle ("the wall time to the
# angle"), and soildem's fill by itself. Figures: particle-steps/s (particles alive summed over the steps /
# wall time) and the wall time, the median of REPS rounds run interleaved (soildem, [baseline,] LAMMPS,
# [LIGGGHTS], soildem, ...); each code's angle_height = atan(2H/D) (H measured as soildem does). The decks
# (scripts/bench/peers/*_protocol.in) say where each peer's case differs from soildem's.
#
# usage: scripts/bench/protocol_benchmark.sh [--json] [--report-only]
#   --json         print the table as JSON (it is always written to results/protocol/table.json)
#   --report-only  rebuild the table from results/protocol/ (no runs)
#   env: REPS (rounds, default 5), SEED (soildem's fill seed, default 1),
#        SOILDEM (binary; default: build-prof/soildem of this tree, configured if absent with
#          -DSOILDEM_ONLY_MODELS=$MODELS and brought up to date with cmake --build),
#        BASELINE (a git revision: built in a git worktree with -DSOILDEM_ONLY_MODELS=$MODELS and timed
#          interleaved with SOILDEM; it must contain that option, commit bd66931 or later; default none),
#        BASELINE_DIR (where baseline builds are kept, one folder per commit; default build-baseline/ of this
#          tree; a built commit is reused), BUILD_JOBS (default 2), PEERS (default: LAMMPS and LIGGGHTS, those
#          installed), PRESETTLE_S (the peers' untimed settle of the read packing, default 0.02 s),
#        WORK (scratch dir), NOTE (a sentence for the table's header, e.g. "development run, machine loaded")
# Output: the table on stdout and in scripts/bench/results/protocol_benchmark.md; the raw runs (JSON, logs,
# the packing, runs.jsonl, table.json) in scripts/bench/results/protocol/. Written for soildem.
# Defaults: ~65 s per round on a quiet 2-core machine with a baseline (~40 s without), plus the baseline's
# build (~3 min at -j2, once per commit).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
peers_dir="$here/peers"
raw="$here/results/protocol"
table="$here/results/protocol_benchmark.md"
reps="${REPS:-5}"
seed="${SEED:-1}"
models="${MODELS:-HSD-mindlin-none-C}"
config="$peers_dir/protocol_soildem.json"
presettle_s="${PRESETTLE_S:-0.02}"
jobs="${BUILD_JOBS:-2}"
json=0 report_only=0
for a in "$@"; do
    case "$a" in
        --json) json=1 ;;
        --report-only) report_only=1 ;;
        *) echo "usage: $0 [--json] [--report-only]" >&2; exit 2 ;;
    esac
done
report() {
    local flag=()
    [ "$json" = 1 ] && flag=(--json)
    python3 "$peers_dir/protocol_report.py" "$raw" "$table" "${flag[@]}"
}
if [ "$report_only" = 1 ]; then report; exit; fi

work="${WORK:-$(mktemp -d /tmp/soildem_protocol.XXXXXX)}"
mkdir -p "$raw" "$work"
export OMP_NUM_THREADS=1  # the peers are serial builds run without mpirun; soildem gets --threads 1
load() { cut -d' ' -f1-3 /proc/loadavg; }
say() { echo "== $*" >&2; }

# ---- binaries ---------------------------------------------------------------------------------------------
build_note=""
if [ -z "${SOILDEM:-}" ]; then
    bdir="$root/build-prof"
    if [ ! -f "$bdir/CMakeCache.txt" ]; then
        say "configuring $bdir (-DSOILDEM_ONLY_MODELS=$models)"
        cmake -S "$root" -B "$bdir" -DCMAKE_BUILD_TYPE=Release -DSOILDEM_ONLY_MODELS="$models" > "$work/cmake-new.log"
    fi
    say "bringing $bdir/soildem up to date"
    t0=$(date +%s)
    cmake --build "$bdir" -j"$jobs" --target soildem > "$work/build-new.log"
    build_note="soildem built (or found up to date) in $(( $(date +%s) - t0 )) s"
    SOILDEM="$bdir/soildem"
fi
bin="$SOILDEM"
[ -x "$bin" ] || { echo "no soildem binary at $bin" >&2; exit 2; }

base_bin="" base_json="null"
if [ -n "${BASELINE:-}" ]; then
    sha=$(git -C "$root" rev-parse --verify "$BASELINE^{commit}")
    if ! git -C "$root" show "$sha:repose/CMakeLists.txt" | grep -q SOILDEM_ONLY_MODELS; then
        echo "BASELINE=$BASELINE ($sha) has no SOILDEM_ONLY_MODELS option (repose/CMakeLists.txt): use commit bd66931 or later" >&2
        exit 2
    fi
    bdir="${BASELINE_DIR:-$root/build-baseline}/$sha"
    base_bin="$bdir/build/soildem"
    note="reused, built earlier"
    if [ ! -x "$base_bin" ]; then
        say "building the baseline $BASELINE = $sha in a git worktree ($bdir/src), -DSOILDEM_ONLY_MODELS=$models, -j$jobs"
        mkdir -p "$bdir"
        rm -rf "$bdir/src"
        git -C "$root" worktree prune
        git -C "$root" worktree add --detach "$bdir/src" "$sha" > "$bdir/worktree.log" 2>&1
        t0=$(date +%s)
        cmake -S "$bdir/src" -B "$bdir/build" -DCMAKE_BUILD_TYPE=Release -DSOILDEM_ONLY_MODELS="$models" > "$bdir/cmake.log"
        cmake --build "$bdir/build" -j"$jobs" --target soildem > "$bdir/build.log"
        note="built in $(( $(date +%s) - t0 )) s at -j$jobs, load $(load) after"
        git -C "$root" worktree remove --force "$bdir/src"  # the binary stays in $bdir/build
    fi
    base_json=$(jq -n --arg rev "$BASELINE" --arg c "$sha" --arg m "$models" --arg b "$base_bin" --arg n "$note" \
        --arg built "$(date -u -r "$base_bin" +%Y-%m-%dT%H:%MZ)" \
        '{rev: $rev, commit: $c, models: $m, binary: $b, build_note: $n, built: $built}')
fi

peers=()
if [ -n "${PEERS+x}" ]; then read -ra peers <<< "$PEERS"
else
    command -v lmp > /dev/null && peers+=(LAMMPS)
    command -v liggghts > /dev/null && peers+=(LIGGGHTS)
fi
for p in "${peers[@]}"; do
    case "$p" in LAMMPS) command -v lmp > /dev/null ;; LIGGGHTS) command -v liggghts > /dev/null ;; *) false ;; esac ||
        { echo "peer $p is unknown or not installed (lmp / liggghts)" >&2; exit 2; }
done

# ---- one soildem round: the whole run and the fill alone -> a line of runs.jsonl -------------------------
# label binary rep
soildem_run() {
    local label="$1" exe="$2" rep="$3" tag="$1.r$3" l0 l1 l2
    local flags=(repose --config "$config" --combo HSD-mindlin-none --rolling C --seed "$seed" --threads 1 --json --quiet)
    l0=$(load)
    /usr/bin/time -v -o "$work/$tag.full.time" "$exe" "${flags[@]}" --dump-fill "$work/$tag.full.fill" \
        --out "$work/$tag.h5" --no-png > "$work/$tag.full.json"
    l1=$(load)
    /usr/bin/time -v -o "$work/$tag.fill.time" "$exe" "${flags[@]}" --benchmark-steps 1 \
        --dump-fill "$work/$tag.fill.fill" > "$work/$tag.fill.json"
    l2=$(load)
    cmp -s "$work/$tag.full.fill" "$work/$tag.fill.fill" ||
        { echo "$label round $rep: the fill-only run's packing differs from the whole run's: its time cannot be subtracted" >&2; exit 1; }
    cp "$work/$tag.full.json" "$raw/$tag.full.json"
    cp "$work/$tag.fill.json" "$raw/$tag.fill.json"
    python3 "$peers_dir/protocol_record.py" soildem "$label" "$rep" "$work/$tag.full.json" "$work/$tag.fill.json" \
        "$work/$tag.full.time" "$work/$tag.fill.time" "$l0|$l1|$l1|$l2" >> "$raw/runs.jsonl"
    jq -r '"\(.code) round \(.rep): lift+settle \(.lift_settle_wall_s | . * 100 | round / 100) s, \(.lift_settle_particle_steps_per_s / 1e4 | round / 100) M p-steps/s, angle \(.angle_height_deg | . * 10 | round / 10) deg"' \
        <<< "$(tail -1 "$raw/runs.jsonl")" >&2
}

# ---- one peer round -> a line of runs.jsonl -------------------------------------------------------------------
peer_run() {
    local code="$1" rep="$2" tag="$1.r$2" l0 l1
    local log="$work/$tag.log"
    l0=$(load)
    case "$code" in
        LAMMPS)
            /usr/bin/time -v -o "$work/$tag.time" lmp -in "$peers_dir/lammps_protocol.in" -var data "$work/lammps.data" \
                -var dt "$dt" -var check "$check" -var presettle "$presettle" -var settle "$settle" \
                -var dump "$work/$tag.dump" -log "$log" -screen none ;;
        LIGGGHTS)  # -screen none makes LIGGGHTS 3.8 crash while it reads a mesh: the screen goes to a file
            /usr/bin/time -v -o "$work/$tag.time" liggghts -in "$peers_dir/liggghts_protocol.in" -var data "$work/liggghts.data" \
                -var dt "$dt" -var presettle "$presettle" -var lift "$lift" -var settle "$settle" -var meshes "$work" \
                -var dump "$work/$tag.dump" -log "$log" -screen "$work/$tag.screen" ;;
    esac
    l1=$(load)
    grep -E "^Loop time|lift_steps|^carried|Fix halt|WARNING" "$log" > "$raw/$tag.log.txt" || true
    cp "$work/$tag.dump" "$raw/$tag.dump"
    python3 "$peers_dir/protocol_record.py" peer "$code" "$rep" "$log" "$work/$tag.dump" "$work/$tag.time" "$l0|$l1" >> "$raw/runs.jsonl"
    jq -r '"\(.code) round \(.rep): lift+settle \(.lift_settle_wall_s | . * 100 | round / 100) s, \(.lift_settle_particle_steps_per_s / 1e4 | round / 100) M p-steps/s, angle \(.angle_height_deg | . * 10 | round / 10) deg"' \
        <<< "$(tail -1 "$raw/runs.jsonl")" >&2
}

# ---- the rounds ---------------------------------------------------------------------------------------------
rm -f "$raw"/*.json "$raw"/*.jsonl "$raw"/*.log.txt "$raw"/*.dump "$raw"/packing.txt
order="soildem${base_bin:+, soildem-baseline}"
for p in "${peers[@]}"; do order+=", $p"; done
say "$reps rounds of: $order; scratch $work"
for rep in $(seq 1 "$reps"); do
    soildem_run soildem "$bin" "$rep"
    if [ "$rep" = 1 ]; then  # the first run's packing and durations feed the peers
        first="$work/soildem.r1.full.json"
        cp "$work/soildem.r1.full.fill" "$raw/packing.txt"
        dt=$(jq -r .dt_s "$first")
        read -r check presettle lift settle < <(python3 -c "
dt = $dt
print(max(1, int(1e-3 / dt)), round($presettle_s / dt), round($(jq -r .lift_time_s "$first") / dt), round($(jq -r .final_settle_time_s "$first") / dt))")
        python3 "$peers_dir/fill_to_data.py" "$raw/packing.txt" "$work/lammps.data" --types 1 \
            --box-radius 0.1 --box-top 0.2 --box-bottom -0.015 > /dev/null
        python3 "$peers_dir/fill_to_data.py" "$raw/packing.txt" "$work/liggghts.data" --types 2 \
            --box-radius 0.1 --box-top 0.2 --box-bottom -0.015 > /dev/null
        python3 "$peers_dir/protocol_meshes.py" "$work" > /dev/null
        say "the peers: $(jq -r .particles_inserted "$first") particles, dt = $dt s, lift test every $check steps, presettle $presettle, lift (LIGGGHTS) $lift, settle $settle steps"
    fi
    if [ -n "$base_bin" ]; then soildem_run soildem-baseline "$base_bin" "$rep"; fi
    for p in "${peers[@]}"; do peer_run "$p" "$rep"; done
done

# ---- what the table says about the run ---------------------------------------------------------------------
versions=""
for p in "${peers[@]}"; do
    case "$p" in
        LAMMPS) versions+="LAMMPS $(lmp -h | sed -n 's/^Large-scale Atomic.*Simulator - //p' | head -1) (Debian lmp); " ;;
        LIGGGHTS) versions+="$( (cd "$work" || exit; liggghts -h -log none 2>&1; true) | sed -n 's/^LIGGGHTS (Version \([^,]*\),.*/\1/p' | head -1) (Debian liggghts); " ;;
    esac
done
dirty=""
git -C "$root" diff --quiet HEAD -- . 2>/dev/null || dirty=" + uncommitted changes"
jq -n --arg date "$(date -u +%Y-%m-%dT%H:%MZ)" --arg machine "$(lscpu | sed -n 's/^Model name: *//p' | head -1)" \
    --arg cores "$(nproc --all)" --arg commit "$(git -C "$root" rev-parse --short HEAD)" --arg dirty "$dirty" \
    --arg soildem "$bin" --arg built "$(date -u -r "$bin" +%Y-%m-%dT%H:%MZ)" --argjson baseline "$base_json" \
    --arg versions "${versions%; }" --arg note "${NOTE:+$NOTE; }$build_note" --argjson reps "$reps" \
    --argjson particles "$(jq .particles_inserted "$first")" --arg seed "$seed" --argjson dt "$dt" \
    --argjson settle_t "$(jq .final_settle_time_s "$first")" --argjson settle "$settle" --argjson pre "$presettle_s" \
    --arg fill_note "The peers' own fill (LAMMPS fix pour at soildem's 0.2 kg/s) is not timed: soildem's pour is an inlet that rises with the packing's surface (10 mm above it), fix pour inserts into a fixed region, so the two fills would not be the same case; both peers start from soildem's packing instead." \
    '{date: $date, machine: $machine, cores: $cores, commit: $commit, dirty: $dirty, soildem: $soildem,
      soildem_built: $built, baseline: $baseline, peers_versions: $versions, note: $note, reps: $reps,
      case: {particles: $particles, seed: $seed, combo: "HSD-mindlin-none + rolling C (mu_r 0.1)", dt_s: $dt,
             final_settle_time_s: $settle_t, settle_steps: $settle, presettle_s: $pre},
      fill_note: $fill_note,
      differences: [
        "Start: soildem lifts its own settled fill, contact histories included; the peers read its positions at rest (no velocities, no contact history) and settle them for the untimed presettle first.",
        "Friction: one coefficient in every code (0.75 particle-particle, 0.6 walls): soildem is run with friction_dynamic = friction_static (the study slides at 0.25).",
        "Normal law: soildem HSD (Hertz, damping for e = 0.5 exactly); LAMMPS hertz/material with damping tsuji at e = 0.5 (Tsuji'"'"'s polynomial, not exactly 0.5); LIGGGHTS hertz with its restitution-based damping.",
        "Tangential law: soildem incremental Mindlin-Deresiewicz (Masing loops, slip annulus); LAMMPS mindlin (history spring k_t = 8 G* a capped at mu N, damped); LIGGGHTS tangential history (incremental spring capped at mu N).",
        "Rolling: soildem type C (K_r = 2.25 k_n mu_r^2 R_r^2 from the current k_n, limit mu_r N R_r, critical damping while elastic); LAMMPS sds with k_roll 6.5 N/m (~ soildem'"'"'s at a resting contact), gamma_roll 0.1 N s/m, mu_roll 0.1; LIGGGHTS epsd2 (k_r = k_t R*^2, no viscous part), not in its optimised kernels.",
        "Walls: soildem steel walls (E 200 GPa) in Hertz with the particle'"'"'s E*; LAMMPS the same E* (E_wall = 2E through its mixing); LIGGGHTS steel. soildem'"'"'s cylinder is a thin shell (inner face, outer face, rims); LAMMPS'"'"'s an open region cylinder whose inner face alone acts; LIGGGHTS'"'"'s a 256-face mesh tube (both faces and rims). The base: a 130 mm disk with its edge in every code (LAMMPS a 5 mm-thick region disk, LIGGGHTS a mesh fan).",
        "Lift end: soildem and LAMMPS by soildem'"'"'s test (bottom 5 mm above the highest top, nothing inside, tested every simulated millisecond; LAMMPS fix halt), LIGGGHTS for soildem'"'"'s lift time (no fix halt in 3.8). LIGGGHTS re-creates its mesh wall fix without the tube after the lift (one mesh wall fix only), restarting the base contacts'"'"' histories.",
        "Final settle: soildem stops when the heap is steady (repose/settle.hpp); the peers run soildem'"'"'s final-settle time. The settle'"'"'s measurements (soildem: H and the profile every 10 ms) are in soildem'"'"'s time; the peers print thermo every 1000 steps.",
        "Floor: soildem removes particles below z = -15 mm each step; the peers lose them when they leave the box (z < -15 mm or |x|, |y| > 0.1 m) at a neighbour rebuild.",
        "Time: soildem'"'"'s wall time is its own clock of the lift and the final settle, per-millisecond checks and heap measurements included (a binary older than those clocks: its whole run less the fill-only run); the peers'"'"' is Loop time, which leaves out their set-up and output."
      ]}' > "$raw/meta.json"
report
