#!/usr/bin/env bash
# Shards of one run journal, started at once by GNU parallel as a job array would start them: calibrate (3 shards)
# and sensitivity (2 shards) on the tiny case must write what one process writes (but for wall times and run
# counts), make every run exactly once between them (the journal's keys equal the single run's, none twice), and
# a merge (--merge) must make nothing, pass on the shards' journal and refuse a plan the journal does not hold.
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
    parallel) parallel --halt now,fail=1 -j"$n" "$soildem" "$@" --jobs 1 --shard {}/"$n" ::: $(seq 0 $((n - 1))) >/dev/null 2>&1 ;;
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
echo "shards ($via): calibrate 3 shards and sensitivity 2 shards equal to one process, every run made once, merge checked"
