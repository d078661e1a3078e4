#!/usr/bin/env bash
# Submits a journalled soildem command as N shards (a SLURM job array) and its merge, which waits for the array:
#   scripts/cluster/submit.sh N PATH/TO/soildem COMMAND [ARGS...]      e.g.
#   scripts/cluster/submit.sh 16 build/soildem calibrate --config soils/scenarios/table3_with_choices.json --out cal
# WAIT=1 blocks until the merge has ended and returns its exit status. Prints the two job ids.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
n="$1"
shift
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: N must be a positive integer, got '$n'" >&2; exit 2; }
array=$(sbatch --parsable --array=0-$((n - 1)) "$here/shard.sbatch" "$@")
wait=()
[[ "${WAIT:-0}" == 1 ]] && wait=(--wait)
echo "shards: job $array (array 0-$((n - 1)))"
merge=$(sbatch --parsable "${wait[@]}" --dependency=afterok:"$array" --kill-on-invalid-dep=yes "$here/merge.sbatch" "$@")
echo "merge: job $merge"
