#!/usr/bin/env bash
# Shards started at once as a job array would start them: calibrate (3 shards), sensitivity (2) and diagnose (2)
# on one run journal each, sweep (2) on one folder, all on the tiny case, must write what one process writes (but for wall times
# and run counts) and make every run exactly once between them (the journal's keys equal the single run's, none
# twice); a merge (--merge) must make nothing, pass on the shards' output and refuse a plan it does not hold.
#   test_shards.sh PATH/TO/soildem                      (ctest: the shards started by GNU parallel)
#   SHARDS_VIA=slurm test_shards.sh PATH/TO/soildem     (a SLURM job array and its merge job, scripts/cluster/)
set -euo pipefail
soildem="$(realpath "$1")"
cluster="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../scripts/cluster" && pwd)"
via="${SHARDS_VIA:-parallel}"
if [[ $via == parallel ]] && ! command -v parallel >/dev/null; then
  echo "SKIP: GNU parallel is not installed (scripts/setup.sh installs it)"
  exit 77
fi
work="$(mktemp -d -t soildem-shards.XXXXXX)"
trap 'rm -rf "$work"' EXIT
cd "$work"  # the scheduler's log files land here
launch() {  # launch N ARGS...: N shards of `soildem ARGS` at once (one run at a time each)
  local n="$1"
  shift
  case "$via" in
    parallel)
      parallel --halt now,fail=1 -j"$n" "$soildem" "$@" --jobs 1 --shard {}/"$n" ::: $(seq 0 $((n - 1))) >"$work/shards.log" 2>&1 ||
        fail "a shard failed: $(grep -v 'runs, \|new runs' "$work/shards.log" | head -5)" ;;
    slurm) WAIT=1 "$cluster/submit.sh" "$n" "$soildem" "$@" >/dev/null ;;  # the array, then its merge job
    *) fail "SHARDS_VIA must be parallel or slurm, got '$via'" ;;
  esac
}
cat >"$work/tiny.json" <<'JSON'
{"geometry": {"cylinder_diameter": 0.02, "cylinder_height": 0.015, "base_diameter": 0.05},
 "protocol": {"fill_height": 0.015, "settle_max_time": 0.3, "lift_max_height": 0.04}}
JSON
fail() { echo "FAIL: $*" >&2; exit 1; }
keys() { python3 -c 'import json,sys; [print(json.loads(l)["key"]) for l in open(sys.argv[1]) if l.strip()]' "$1" | sort; }
same_keys_once() {  # journal A and journal B hold the same runs, B each once
  diff <(keys "$1" | uniq) <(keys "$2") >/dev/null || fail "$2: not the runs of $1, or a run made twice"
}
no_wall() { sed -E 's/wall time [0-9.]+ s//; s/[0-9]+ runs? made[^,;.)]*//g' "$1"; }

calibrate=(calibrate --config "$work/tiny.json" --combos 1.2.2,3.2.3 --seeds 2)
"$soildem" "${calibrate[@]}" --out "$work/cal1" --jobs 1 2>/dev/null
launch 3 "${calibrate[@]}" --out "$work/cal3"
same_keys_once "$work/cal1/calibration_runs.jsonl" "$work/cal3/calibration_runs.jsonl"
cmp -s "$work/cal1/calibration.csv" "$work/cal3/calibration.csv" || fail "sharded calibration.csv differs"
cmp -s "$work/cal1/calibration_points.csv" "$work/cal3/calibration_points.csv" || fail "sharded calibration_points.csv differs"
diff <(no_wall "$work/cal1/calibration.md") <(no_wall "$work/cal3/calibration.md") >/dev/null || fail "sharded calibration.md differs"
lines=$(wc -l <"$work/cal3/calibration_runs.jsonl")
"$soildem" "${calibrate[@]}" --out "$work/cal3" --merge 2>"$work/merge.err" || fail "the merge refused a complete journal"
grep -q "(0 made by this process), 0 lines repeating a run, 0 runs of another plan" "$work/merge.err" || fail "merge: $(cat "$work/merge.err")"
[[ $(wc -l <"$work/cal3/calibration_runs.jsonl") == "$lines" ]] || fail "the merge made runs"
if "$soildem" calibrate --config "$work/tiny.json" --combos 1.2.2,3.2.3 --seeds 3 --out "$work/cal3" --merge 2>"$work/merge.err"; then
  fail "the merge accepted a plan (3 seeds) the journal does not hold"
fi
grep -q "not in the journal" "$work/merge.err" || fail "merge of another plan: $(cat "$work/merge.err")"

sensitivity=(sensitivity --config "$work/tiny.json" --combos 1.2.2 --trajectories 2 --levels 2 --seeds 2)
"$soildem" "${sensitivity[@]}" --out "$work/sen1" --jobs 1 >/dev/null 2>&1
launch 2 "${sensitivity[@]}" --out "$work/sen2"
same_keys_once "$work/sen1/sensitivity_runs.jsonl" "$work/sen2/sensitivity_runs.jsonl"
cmp -s "$work/sen1/sensitivity.csv" "$work/sen2/sensitivity.csv" || fail "sharded sensitivity.csv differs"
cat >"$work/measured.csv" <<'CSV'
soil,moisture_pct,angle_deg,angle_min_deg,angle_max_deg,clay_pct
sandy loam,12,15.1,14.8,15.4,15
light loam,22,20.0,19.0,21.0,25
medium loam,28.5,25.0,24.0,26.0,37.5
CSV
diagnose=(diagnose --measured "$work/measured.csv" --baseline 3.2.1 --config "$work/tiny.json" --candidates clay_cohesion
          --seeds 1 --rounds 1 --quiet)
"$soildem" "${diagnose[@]}" --out "$work/dia1" --jobs 1 >/dev/null 2>&1
launch 2 "${diagnose[@]}" --out "$work/dia2"
same_keys_once "$work/dia1/runs.jsonl" "$work/dia2/runs.jsonl"
cmp -s "$work/dia1/diagnosis.csv" "$work/dia2/diagnosis.csv" || fail "sharded diagnosis.csv differs"
diff <(no_wall "$work/dia1/diagnosis.md" | grep -v '^Produced by') <(no_wall "$work/dia2/diagnosis.md" | grep -v '^Produced by') >/dev/null ||
  fail "sharded diagnosis.md differs"
"$soildem" "${diagnose[@]}" --out "$work/dia2" --merge >/dev/null 2>"$work/merge.err" || fail "the diagnosis merge refused: $(cat "$work/merge.err")"

sweep=(sweep --config "$work/tiny.json" --combos 1.2.2,3.2.3 --seeds 2 --quiet)
"$soildem" "${sweep[@]}" --out "$work/sw1" --jobs 1 >/dev/null 2>&1
launch 2 "${sweep[@]}" --out "$work/sw2"
angles() { python3 -c 'import json,sys,glob; [print(f.split("/")[-1], json.load(open(f))["results"]["angle_height_deg"]) for f in sorted(glob.glob(sys.argv[1] + "/runs/*.json"))]' "$1"; }
diff <(angles "$work/sw1") <(angles "$work/sw2") >/dev/null || fail "sharded sweep's angles differ"
"$soildem" "${sweep[@]}" --out "$work/sw2" --merge 2>"$work/merge.err" || fail "the sweep's merge refused: $(cat "$work/merge.err")"
grep -q "4 of 4 planned runs present; 0 missing, 0 with other parameters, 0 not of this plan" "$work/merge.err" || fail "sweep merge: $(cat "$work/merge.err")"
if "$soildem" sweep --config "$work/tiny.json" --combos 1.2.2 --seeds 3 --out "$work/sw2" --merge 2>"$work/merge.err"; then
  fail "the sweep's merge accepted a folder missing a run"
fi
grep -q "1 missing (1.2.2_LSD-coulomb-linear_seed3), 0 with other parameters, 2 not of this plan" "$work/merge.err" || fail "sweep merge: $(cat "$work/merge.err")"

echo "shards ($via): calibrate 3 shards, sensitivity 2, diagnose 2 and sweep 2 equal to one process, every run made once, merge checked"
