#!/usr/bin/env bash
#SBATCH --job-name=soildem-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=soildem-merge-%j.out
# The merge after a shard array (submit.sh makes it depend on the array): makes no run, refuses a journal with a run
# missing, made twice or of another configuration, and writes the command's outputs.
#   sbatch --dependency=afterok:ARRAY_ID scripts/cluster/merge.sbatch PATH/TO/soildem COMMAND [ARGS...]
set -euo pipefail
soildem="$1"
shift
exec "$soildem" "$@" --merge
